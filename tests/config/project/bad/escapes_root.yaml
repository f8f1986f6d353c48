# expect: 5:11: pipeline: path '../../../../tasks/pipelines/pick_and_place.yaml' escapes the root folder
kind: task
name: escapes_root
cell: ../cells/cell.yaml
pipeline: ../../../../tasks/pipelines/pick_and_place.yaml
products: [../objects]
jobs:
  - {name: one, product: box, pick: {xyz: [0.5, 0, 0.04]}, place: {fixture: desk}}
