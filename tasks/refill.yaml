# yaml-language-server: $schema=../schemas/task.schema.json
# Refill the two side shelves from the pick tray; products lie with their label towards the robot.
# Each pick pose is the rough estimate of 4.3; on the simulator each product really stands 0.5-1 cm
# and 1-3 deg either way off it (`sim_offset`, ignored by a real backend), so the visual servo of
# 4.3.1 has to find the difference and the exponential reconnection (4.9) to absorb it. P_B on the
# left stands 3 deg clockwise: planned with joint 5 next to its limit, that lift used to fail.
kind: task
name: refill
cell: ../cells/action_cube.yaml
pipeline: pipelines/pick_and_place.yaml
products: [../objects]
planner:
  planner: BKPIECE1
  selection: first_feasible
  workers: 1
  seed: 7
jobs:
  - name: pa_right_bottom
    product: P_A
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
    sim_offset: {xyz: [0.008, -0.006, 0], rpy: [0, 0, -0.03]}
  - name: pb_left_top
    product: P_B
    pick: {xyz: [0.84, -0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: left_shelf, layer: top, facing: center}
    sim_offset: {xyz: [-0.006, 0.01, 0], rpy: [0, 0, -0.0524]}
  - name: tea_right_top
    product: tea_box
    pick: {xyz: [0.86, 0.0, 0.04], rpy: [0, 0, 2.9]}
    place: {fixture: right_shelf, layer: top, facing: left}
    sim_offset: {xyz: [0.01, 0.004, 0], rpy: [0, 0, 0.03]}
  - name: crackers_left_bottom
    product: cracker_box
    pick: {xyz: [0.82, 0.12, 0.04], rpy: [0, 0, -2.9]}
    place: {fixture: left_shelf, layer: bottom, facing: right}
    sim_offset: {xyz: [-0.005, -0.008, 0], rpy: [0, 0, 0.02]}
