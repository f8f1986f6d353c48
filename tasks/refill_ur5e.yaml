# yaml-language-server: $schema=../schemas/task.schema.json
# tasks/refill.yaml on the UR5e-like 6-DOF arm of cells/ur5e_cube.yaml: the same products, the
# same pipeline, planned and run by the same engine and skills (issue 11; thesis 4.1 used a UR5).
# The cell's tray stands 0.29 m nearer the base than the action cube's (the UR5e's reach), so the
# pick poses do too; their spread, the rough estimates and the `sim_offset`s are refill.yaml's.
# Within this reach the top grasp is feasible where the iiwa could not reach it, and the engine
# takes the first feasible grasp: P_A reaches the bottom board hanging in the fingers, the
# gripper turning 1.5 rad about it (a gripper pivot in R4 and R5).
kind: task
name: refill_ur5e
cell: ../cells/ur5e_cube.yaml
pipeline: pipelines/pick_and_place.yaml
products: [../objects]
planner:
  planner: RRTConnect
  selection: first_feasible
  workers: 1
  seed: 7
jobs:
  - name: pa_right_bottom
    product: P_A
    pick: {xyz: [0.55, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
    sim_offset: {xyz: [0.008, -0.006, 0], rpy: [0, 0, 0.04]}
  - name: pb_left_top
    product: P_B
    pick: {xyz: [0.55, -0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: left_shelf, layer: top, facing: center}
    sim_offset: {xyz: [-0.006, 0.01, 0], rpy: [0, 0, 0.03]}
  # refill.yaml puts the tea box on the right shelf's top board (0.58 m). The 6-DOF arm holds
  # its top grasp upright over that facing only 0.3-0.5 rad short of the pose, so the plan is a
  # small gripper pivot; the tea box is light with a short lever (60 g, 4 cm from the grasp to its
  # CoM; P_A: 120 g, 4.7 cm) and at that tilt gravity does not overcome the pads' friction: it
  # stays in the fingers (pivot_not_happened, measured on the simulator at 0.29 and 0.54 rad).
  # The left shelf's top board (0.45 m) is open above and in reach: placed from above, no pivot.
  - name: tea_left_top
    product: tea_box
    pick: {xyz: [0.57, 0.0, 0.04], rpy: [0, 0, 2.9]}
    place: {fixture: left_shelf, layer: top, facing: left}
    sim_offset: {xyz: [0.01, 0.004, 0], rpy: [0, 0, 0.03]}
  - name: crackers_left_bottom
    product: cracker_box
    pick: {xyz: [0.53, 0.12, 0.04], rpy: [0, 0, -2.9]}
    place: {fixture: left_shelf, layer: bottom, facing: right}
    sim_offset: {xyz: [-0.005, -0.008, 0], rpy: [0, 0, 0.02]}
