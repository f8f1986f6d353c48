# yaml-language-server: $schema=../../schemas/task.schema.json
# Two jobs of tasks/refill.yaml for the interruption tests: P_B plans fast, the cracker box slowly
# (its R4 takes about a second), so a signal sent when P_B is planned lands while planning.
kind: task
name: two_jobs
cell: ../../cells/action_cube.yaml
pipeline: ../../tasks/pipelines/pick_and_place.yaml
products: [../../objects]
planner:
  planner: RRTConnect
  selection: first_feasible
  workers: 1
  seed: 7
jobs:
  - name: pb_left_top
    product: P_B
    pick: {xyz: [0.84, -0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: left_shelf, layer: top, facing: center}
    sim_offset: {xyz: [-0.006, 0.01, 0], rpy: [0, 0, 0.03]}
  - name: crackers_left_bottom
    product: cracker_box
    pick: {xyz: [0.82, 0.12, 0.04], rpy: [0, 0, -2.9]}
    place: {fixture: left_shelf, layer: bottom, facing: right}
    sim_offset: {xyz: [-0.005, -0.008, 0], rpy: [0, 0, 0.02]}
