# yaml-language-server: $schema=../../../schemas/task.schema.json
# The gripper's fingers cannot go between two neighbours 8.9 cm apart: the job 'between' is
# blocked by the stocked P_B on one side and the P_A the job 'first' placed on the other.
kind: task
name: between_neighbours
cell: ../cells/narrow_facings.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects]
planner: {seed: 7}
stock:
  - {product: P_B, fixture: right_shelf, layer: bottom, facing: f5}
jobs:
  - name: first
    product: P_A
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: f3}
  - name: between
    product: P_A
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: f4}
