# yaml-language-server: $schema=../../../../schemas/task.schema.json
kind: task
name: good
cell: ../cells/cell.yaml
pipeline: pipelines/pipe.yaml
products: [../objects]
jobs:
  - name: one
    product: box
    pick: {xyz: [0.5, 0, 0.04], rpy: [0, 0, 0]}
    place: {fixture: shelf, layer: high, facing: b}
  - name: two
    product: box
    pick: {xyz: [0.5, 0.1, 0.04], rpy: [0, 0, 0]}
    place: {fixture: desk}
