# yaml-language-server: $schema=../../../schemas/task.schema.json
# Reliability experiment (4.1.1, table 4.1): P_B picked standing from the tray and held. The place
# target only completes the planned chain R1-R5; the experiment replaces R4 with its motions.
kind: task
name: reliability_hold_p_b
cell: ../../../cells/action_cube.yaml
pipeline: ../pipelines/reliability.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7, lift_height: 0.15}
jobs:
  - name: hold
    product: P_B
    pick: {xyz: [0.84, -0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: top, facing: center}
