# yaml-language-server: $schema=../schemas/cell.schema.json
# A UR5e-like 6-DOF arm in a cell like the action cube (section 4.4): the same WSG-50 hand,
# fingertip pads and eye-in-hand camera, a pick tray in front, shelves on both sides.
# The tray (0.55 m ahead, not 0.84 m) and the shelves (0.22 m ahead and 0.48 m to the side,
# not 0.30 m and 0.52 m) stand nearer the base, within the UR5e's published 0.85 m reach
# (shoulder to flange) with the hand's 0.13 m to the grasp point and the wrist behind it;
# shelf sizes and layers are the action cube's.
# World frame: robot base on the table top, x forward (towards the tray), z up.
kind: cell
name: ur5e_cube
robot:
  urdf: urdf/ur5e_wsg50.urdf
  base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  # facing the tray (pan half a turn: the UR's zero pose stretches along -x), elbow and wrist 2
  # bent, hand pointing down in front: away from the elbow, wrist and shoulder singularities
  home: [3.1415927, -1.8, 1.8, -1.5707963, -1.5707963, 0.0]
  grasp_frame: grasp_frame
  camera_frame: camera_optical_frame
  arm_joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint,
               wrist_1_joint, wrist_2_joint, wrist_3_joint]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  # the same hand as the action cube's: the links whose shapes touch products in the simulator;
  # of them, the pads' rubber grips
  hand_links: [wsg_palm, wsg_finger_left, wsg_fingertip_left, wsg_finger_right,
               wsg_fingertip_right, camera_link]
  pad_links: [wsg_fingertip_left, wsg_fingertip_right]
  # Universal Robots publish no joint acceleration limits: conservative planning values [rad/s^2]
  acceleration_limits: [3.0, 3.0, 3.0, 3.0, 3.0, 3.0]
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
    pose: {xyz: [0.2, 0, -0.75], rpy: [0, 0, 0]}
    size: [1.2, 1.2, 0.75]
  - type: tray
    name: pick_tray
    pose: {xyz: [0.55, 0, 0], rpy: [0, 0, 0]}
    size: [0.30, 0.40, 0.04]
  - type: shelf
    name: right_shelf
    # open front faces the robot (+y in the world)
    pose: {xyz: [0.22, -0.48, 0], rpy: [0, 0, 1.5707963]}
    size: [0.30, 0.66, 0.80]
    layers:
      - {name: bottom, height: 0.10, facings: [left, center, right]}
      - {name: middle, height: 0.33, facings: [left, center, right]}
      - {name: top, height: 0.58, facings: [left, center, right]}
  - type: shelf
    name: left_shelf
    pose: {xyz: [0.22, 0.48, 0], rpy: [0, 0, -1.5707963]}
    size: [0.30, 0.66, 0.80]
    layers:
      - {name: bottom, height: 0.10, facings: [left, center, right]}
      - {name: top, height: 0.45, facings: [left, center, right]}
