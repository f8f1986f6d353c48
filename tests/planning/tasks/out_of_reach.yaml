# yaml-language-server: $schema=../../../schemas/task.schema.json
# A typo in the pick pose (1.84 m for 0.84 m) puts the product a metre beyond the tray.
kind: task
name: out_of_reach
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects]
planner: {seed: 7}
jobs:
  - name: typo
    product: P_A
    pick: {xyz: [1.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
