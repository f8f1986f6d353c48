# yaml-language-server: $schema=../schemas/cell.schema.json
# The lab cell of thesis section 4.4 (KUKA action cube): an LBR iiwa 7 on a table,
# a pick tray in front, shelves on both sides with three facings per layer.
# World frame: robot base on the table top, x forward (towards the tray), z up.
kind: cell
name: action_cube
robot:
  urdf: urdf/iiwa7_wsg50.urdf
  base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  home: [0.0, 0.35, 0.0, -1.45, 0.0, 1.2, 0.0]
  grasp_frame: grasp_frame
  camera_frame: camera_optical_frame
  arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4,
               iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  # the links whose shapes touch products in the simulator; of them, the pads' rubber grips
  hand_links: [wsg_palm, wsg_finger_left, wsg_fingertip_left, wsg_finger_right,
               wsg_fingertip_right, camera_link]
  pad_links: [wsg_fingertip_left, wsg_fingertip_right]
  # KUKA publishes no acceleration limits: conservative planning values [rad/s^2]
  acceleration_limits: [3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0]
gripper:
  max_force: 10.0        # per finger in use [N] (20 N hard stop)
  min_force: 1.0
  command_rate: 50.0     # WSG-50 script interface (appendix C)
  dead_band: 0.005       # commands under 5 mm/s are clipped to zero
  max_width: 0.11
pad:
  delta: 0.004824        # (B.1)
  gamma: 0.2545
  k: 4.0                 # appendix B.2
  sigma0: 50.0           # table 3.1
  radius: 0.025
tactile:
  rate: 500.0
  force_noise: 0.02
  torque_noise: 0.0002
  torque_scale: 0.99     # (B.2) from the torsional rub (skills/torsional_rub.py): P_B 0.992
sim:                     # the truth: only the simulator reads this block (the controller: pad, tactile)
  pad:
    delta: 0.00498       # [m/N^gamma] (2.24): the identification (B.1) is a few % off
    gamma: 0.262
    k: 3.6               # (2.23): appendix B.2 rounds to 4
    radius: 0.025
    material:            # torsional stiffness (16/3) G a^3 (Mindlin): 0.70 N m/rad at 5 N
      shear_modulus: 3.0e+5   # [Pa] cast silicone, 0.1-0.5 MPa
      reference_force: 5.0    # [N]
    damping_time: 0.002  # [s] the rubber's loss
    finger_spread: 0.04  # left pad 4 % stiffer and grippier, right pad 4 % less
  tactile:
    rate: 500.0
    force_gain: 0.97
    torque_gain: 0.92
    cross_talk: 0.01
    origin_offset: [0.0, 0.0005, 0.0]   # [m] calibrated origin off the pad centre
    force_noise: 0.02
    torque_noise: 0.0002
    bias_drift: 0.005
camera:                  # RealSense D435i colour stream
  width: 640
  height: 480
  fx: 615.0
  fy: 615.0
  cx: 320.0
  cy: 240.0
fixtures:
  - type: box
    name: table
    pose: {xyz: [0.3, 0, -0.75], rpy: [0, 0, 0]}
    size: [1.4, 1.4, 0.75]
  - type: tray
    name: pick_tray
    pose: {xyz: [0.84, 0, 0], rpy: [0, 0, 0]}
    size: [0.30, 0.40, 0.04]
  - type: shelf
    name: right_shelf
    # open front faces the robot (+y in the world)
    pose: {xyz: [0.30, -0.52, 0], rpy: [0, 0, 1.5707963]}
    size: [0.30, 0.66, 0.80]
    layers:
      - {name: bottom, height: 0.10, facings: [left, center, right]}
      - {name: middle, height: 0.33, facings: [left, center, right]}
      - {name: top, height: 0.58, facings: [left, center, right]}
  - type: shelf
    name: left_shelf
    pose: {xyz: [0.30, 0.52, 0], rpy: [0, 0, -1.5707963]}
    size: [0.30, 0.66, 0.80]
    layers:
      - {name: bottom, height: 0.10, facings: [left, center, right]}
      - {name: top, height: 0.45, facings: [left, center, right]}
