# yaml-language-server: $schema=../../schemas/task.schema.json
# One job of tasks/refill.yaml for the campaign tests: the tea box to the right shelf's top layer,
# the shipped task's fastest job (a few seconds of wall time, visual servo and push included).
kind: task
name: one_job
cell: ../../cells/action_cube.yaml
pipeline: ../../tasks/pipelines/pick_and_place.yaml
products: [../../objects]
planner:
  planner: RRTConnect
  selection: first_feasible
  workers: 1
  seed: 7
jobs:
  - name: tea_right_top
    product: tea_box
    pick: {xyz: [0.86, 0.0, 0.04], rpy: [0, 0, 2.9]}
    place: {fixture: right_shelf, layer: top, facing: left}
    sim_offset: {xyz: [0.01, 0.004, 0], rpy: [0, 0, 0.03]}
