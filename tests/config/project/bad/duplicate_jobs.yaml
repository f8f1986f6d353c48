# expect: 8:3: jobs: job names must be unique; repeated: one
kind: task
name: duplicate_jobs
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [../objects]
jobs:
  - {name: one, product: box, pick: {xyz: [0.5, 0, 0.04]}, place: {fixture: desk}}
  - {name: one, product: box, pick: {xyz: [0.5, 0, 0.04]}, place: {fixture: desk}}
