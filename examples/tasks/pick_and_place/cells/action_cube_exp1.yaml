# yaml-language-server: $schema=../../../../schemas/cell.schema.json
# Experiment 1's cell (thesis 4.4.1): cells/action_cube.yaml with the right shelf deeper, narrower in its
# bottom layer and further from the arm. Only examples/tasks/pick_and_place/exp1_pa_narrow_shelf.yaml uses it.
# (It lives beside the task, not in examples/cells/: a cells/ folder next to examples/objects/ would make
# examples/ the project root of every example task, see runner/config/loader.py find_root.)
#
# Why it differs. The thesis' exp. 1 ran a UR5 on a mobile base parked in front of the shelf (fig. 4.4);
# its plan holds P_A level at the pre-place (m_41 = 0) and turns the gripper there (m_51 = 1) because the
# level hand does not fit into the narrow bottom layer. In the shipped cell the iiwa stands on the table
# 0.37 m from the shelf's front: there a level grasp of the upright P_A at the bottom layer's pre-place
# needs the elbow folded past joint 4's 120 deg limit (no level pose for back-offs to 0.26 m and rises to
# 0.3 m), while at the place itself it fits, so the turn had to happen in R4. Here, as with the mobile
# base, the shelf stands where the level hand reaches the pre-place, and the layer is what forbids the
# level entry:
#   - shelf front 0.58 m from the base (centre 0.78 m), depth 0.40 m: the bottom centre facing is 0.21 m
#     deep, so a level hand at the place puts the wrist (iiwa link 6, radius 0.058 m) inside the layer;
#   - middle board at 0.275 m: the bottom layer is 0.155 m high, 5 mm over P_A (0.14 m plus the 1 cm
#     place hover) and 4 cm over the front grasp's axis: fingers, palm (+-2.5 cm) and P_A fit, link 6
#     does not. Tilted about the grasp axis by 0.14 rad or more, the hand clears the board (with the
#     board at 0.29 m, 0.05 rad sufficed: too little for P_A to slide in the fingers).
# The shelf stands on its own stand at table height (the table ends at y = -0.7 m); fixtures are static.
kind: cell
name: action_cube_exp1
robot:
  urdf: ../../../../cells/urdf/iiwa7_wsg50.urdf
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
    pose: {xyz: [0.30, -0.78, 0], rpy: [0, 0, 1.5707963]}
    size: [0.40, 0.66, 0.80]
    layers:
      - {name: bottom, height: 0.10, facings: [left, center, right]}
      - {name: middle, height: 0.275, facings: [left, center, right]}
      - {name: top, height: 0.58, facings: [left, center, right]}
  - type: shelf
    name: left_shelf
    pose: {xyz: [0.30, 0.52, 0], rpy: [0, 0, -1.5707963]}
    size: [0.30, 0.66, 0.80]
    layers:
      - {name: bottom, height: 0.10, facings: [left, center, right]}
      - {name: top, height: 0.45, facings: [left, center, right]}
