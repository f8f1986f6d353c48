# expect: 4:7: cell: file not found: '../cells/nope.yaml'
kind: task
name: missing_file
cell: ../cells/nope.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [../objects]
jobs:
  - {name: one, product: box, pick: {xyz: [0.5, 0, 0.04]}, place: {fixture: desk}}
