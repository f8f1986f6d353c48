# yaml-language-server: $schema=../../../../schemas/cell.schema.json
kind: cell
name: test_cell
robot:
  urdf: urdf/arm7.urdf
  home: [0.0, 0.1, 0.2, -0.3, 0.0, 0.4, 0.0]
  arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4,
               iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  hand_links: [wsg_finger_left, wsg_finger_right]
  pad_links: [wsg_finger_left, wsg_finger_right]
  acceleration_limits: [3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0]
fixtures:
  - type: tray
    name: tray
    pose: {xyz: [0.5, 0, 0], rpy: [0, 0, 0]}
    size: [0.3, 0.4, 0.04]
  - type: shelf
    name: shelf
    pose: {xyz: [0.3, -0.6, 0], rpy: [0, 0, 1.5707963]}
    size: [0.3, 0.6, 0.8]
    layers:
      - {name: low, height: 0.1, facings: [a, b, c]}
      - {name: high, height: 0.5, facings: [a, b, c]}
  - type: desk
    name: desk
    pose: {xyz: [0.0, 0.6, 0], quat: [1, 0, 0, 0]}
    size: [0.5, 0.5, 0.7]
