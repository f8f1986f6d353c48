# yaml-language-server: $schema=../../../schemas/task.schema.json
# Section 4.1.1: the same job with mu under-estimated by 72 %: too much force, no pivot.
kind: task
name: pa_mu_under
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7}
jobs:
  - name: pivot
    product: P_A_mu_under
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
