# expect: 9:9: robot.urdf: missing_parent.urdf does not load (see its errors)
# expect-file: urdf/missing_parent.urdf:13:46: joint iiwa_joint_4: parent link 'iiwa_link3' does not exist (did you mean 'iiwa_link_3'?); links: iiwa_link_0, iiwa_link_1, iiwa_link_2, iiwa_link_3, iiwa_link_4, iiwa_link_5, iiwa_link_6, iiwa_link_7, wsg_finger_left, wsg_finger_right, grasp_frame, camera_optical_frame
# A joint hangs from a link the URDF never defines (a typo): Pinocchio's parser only says the file
# "does not contain a valid URDF model"; `validate` points at the joint's <parent> line.
kind: cell
name: missing_parent
robot:
  home: [0, 0, 0, 0, 0, 0, 0]
  urdf: urdf/missing_parent.urdf
