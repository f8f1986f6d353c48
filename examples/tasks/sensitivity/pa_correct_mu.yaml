# yaml-language-server: $schema=../../../schemas/task.schema.json
# Section 4.1.1: P_A's gripper pivot into the bottom layer with the estimated mu (0.68): succeeds.
kind: task
name: pa_correct_mu
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7}
jobs:
  - name: pivot
    product: P_A
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
