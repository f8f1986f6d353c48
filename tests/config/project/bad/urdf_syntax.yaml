# expect: 7:9: robot.urdf: not_xml.urdf is not a URDF (see its errors)
# expect-file: urdf/not_xml.urdf:6:3: not well-formed XML: mismatched tag
kind: cell
name: urdf_syntax
robot:
  home: [0, 0, 0, 0, 0, 0, 0]
  urdf: urdf/not_xml.urdf
  arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4,
               iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  hand_links: [wsg_finger_left, wsg_finger_right]
  pad_links: [wsg_finger_left, wsg_finger_right]
  acceleration_limits: [3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0]
