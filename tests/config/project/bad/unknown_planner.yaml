# expect: 7:20: planner.planner: 'PRM' is not one of: RRTConnect, RRT,
kind: task
name: unknown_planner
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [../objects]
planner: {planner: PRM}
jobs:
  - {name: one, product: box, pick: {xyz: [0.5, 0, 0.04]}, place: {fixture: desk}}
