# yaml-language-server: $schema=../../schemas/task.schema.json
# P_B off the top left facing onto the tray (tasks/remove_expired.yaml's second job), carried by
# the planner of 4.1 (pipelines/vertical_transfer.yaml).
kind: task
name: vertical_transfer
cell: ../../cells/action_cube.yaml
pipeline: pipelines/vertical_transfer.yaml
products: [../../objects]
planner:
  planner: RRTConnect
  selection: first_feasible
  workers: 1
  seed: 7
  lift_height: 0.04
jobs:
  - name: pb_off_left_top
    product: P_B
    pick: {xyz: [0.30, 0.53, 0.45], rpy: [0, 0, -1.5707963]}
    place: {fixture: pick_tray, at: {xyz: [0.07, 0.10, 0], rpy: [0, 0, 3.1415927]}}
