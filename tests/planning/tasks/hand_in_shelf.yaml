# yaml-language-server: $schema=../../../schemas/task.schema.json
# P_A stands on the table just beyond the right shelf's side panel, its label towards the robot:
# the front grasp would have to come through the shelf.
kind: task
name: hand_in_shelf
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects]
planner: {seed: 7}
jobs:
  - name: behind_the_shelf
    product: P_A
    pick: {xyz: [0.665, -0.52, 0.0], rpy: [0, 0, 3.1415927]}
    place: {fixture: left_shelf, layer: bottom, facing: center}
