# yaml-language-server: $schema=../../../schemas/task.schema.json
# Section 4.4.2: P_B standing on the tray, label towards the robot, onto the top layer of the right
# shelf. The thesis' plan: slipping avoidance in every request, no pivoting.
kind: task
name: exp2_pb_standing
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7}
jobs:
  - name: exp2
    product: P_B
    pick: {xyz: [0.84, -0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: top, facing: center}
    sim_offset: {xyz: [-0.006, 0.01, 0], rpy: [0, 0, 0.03]}   # placed by hand: ~1 cm off the rough pose, the servo finds it
