# expect: 16:16: robot.arm_joints[0]: joint 'iiwa_joint_1' is not in renamed_joints.urdf; joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint
# expect: 16:30: robot.arm_joints[1]: joint 'iiwa_joint_2' is not in renamed_joints.urdf; joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint
# expect: 16:44: robot.arm_joints[2]: joint 'iiwa_joint_3' is not in renamed_joints.urdf; joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint
# expect: 16:58: robot.arm_joints[3]: joint 'iiwa_joint_4' is not in renamed_joints.urdf; joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint
# expect: 17:16: robot.arm_joints[4]: joint 'iiwa_joint_5' is not in renamed_joints.urdf; joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint
# expect: 17:30: robot.arm_joints[5]: joint 'iiwa_joint_6' is not in renamed_joints.urdf; joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint
# expect: 17:44: robot.arm_joints[6]: joint 'iiwa_joint_7' is not in renamed_joints.urdf; joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint
# A URDF taken from another source names the arm's joints its own way (KUKA's A1..A7): it is a
# valid URDF and Pinocchio loads it, but the cell's arm_joints name the joints of another one, so
# `validate` refuses the cell at each name, listing the URDF's, instead of `run` dying with an IndexError.
kind: cell
name: renamed_joints
robot:
  home: [0, 0, 0, 0, 0, 0, 0]
  urdf: urdf/renamed_joints.urdf
  arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4,
               iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  hand_links: [wsg_finger_left, wsg_finger_right]
  pad_links: [wsg_finger_left, wsg_finger_right]
  acceleration_limits: [3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0]
