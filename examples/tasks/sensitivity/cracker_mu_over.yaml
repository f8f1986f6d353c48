# yaml-language-server: $schema=../../../schemas/task.schema.json
# Section 4.1.1: the same job with mu over-estimated by 18 % (0.85): too little force, the box slips out.
kind: task
name: cracker_mu_over
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7}
jobs:
  - name: pivot
    product: cracker_box_mu_over
    pick: {xyz: [0.84, -0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: left_shelf, layer: bottom, facing: center}
