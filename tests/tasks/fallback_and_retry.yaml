# yaml-language-server: $schema=../../schemas/task.schema.json
# One job of tasks/refill.yaml (P_A 1 cm off its rough pose) through a pipeline with a retry and a
# fallback (pipelines/fallback_and_retry.yaml), for tests/execution/test_pipeline_containers.py.
kind: task
name: fallback_and_retry
cell: ../../cells/action_cube.yaml
pipeline: pipelines/fallback_and_retry.yaml
products: [../../objects]
planner:
  planner: RRTConnect
  selection: first_feasible
  workers: 1
  seed: 7
jobs:
  - name: pa_right_bottom
    product: P_A
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
    sim_offset: {xyz: [0.008, -0.006, 0], rpy: [0, 0, -0.03]}
