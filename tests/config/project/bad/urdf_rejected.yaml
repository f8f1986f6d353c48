# expect: 7:9: robot.urdf: Pinocchio cannot load no_limit.urdf: Joint [iiwa_joint_2] is of type REVOLUTE but it does not specify limits; joint xml is not initialized correctly
# Whatever Pinocchio refuses, validate refuses too, in the parser's own words (run loads it the same way).
kind: cell
name: urdf_rejected
robot:
  home: [0, 0, 0, 0, 0, 0, 0]
  urdf: urdf/no_limit.urdf
  arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4,
               iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  hand_links: [wsg_finger_left, wsg_finger_right]
  pad_links: [wsg_finger_left, wsg_finger_right]
  acceleration_limits: [3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0]
