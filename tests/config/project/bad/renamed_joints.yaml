# expect: 9:9: robot.urdf: renamed_joints.urdf lacks the arm joints the engine drives: iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4, iiwa_joint_5, iiwa_joint_6, iiwa_joint_7; its joints: A1, A2, A3, A4, A5, A6, A7, wsg_finger_left_joint, wsg_finger_right_joint
# A URDF taken from another source names the arm's joints its own way (KUKA's A1..A7): it is a
# valid URDF and Pinocchio loads it, but the engine addresses the joints by name, so `validate`
# refuses the cell instead of `run` dying with an IndexError.
kind: cell
name: renamed_joints
robot:
  home: [0, 0, 0, 0, 0, 0, 0]
  urdf: urdf/renamed_joints.urdf
