# expect: 9:9: robot.urdf: missing_parent.urdf does not load (see its errors)
# expect-file: urdf/missing_parent.urdf:13:46: joint iiwa_joint_4: parent link 'iiwa_link3' does not exist (did you mean 'iiwa_link_3'?); links: iiwa_link_0, iiwa_link_1, iiwa_link_2, iiwa_link_3, iiwa_link_4, iiwa_link_5, iiwa_link_6, iiwa_link_7, wsg_finger_left, wsg_finger_right, grasp_frame, camera_optical_frame
# A joint hangs from a link the URDF never defines (a typo): Pinocchio's parser only says the file
# "does not contain a valid URDF model"; `validate` points at the joint's <parent> line.
kind: cell
name: missing_parent
robot:
  home: [0, 0, 0, 0, 0, 0, 0]
  urdf: urdf/missing_parent.urdf
  arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4,
               iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  hand_links: [wsg_finger_left, wsg_finger_right]
  pad_links: [wsg_finger_left, wsg_finger_right]
  acceleration_limits: [3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0]
