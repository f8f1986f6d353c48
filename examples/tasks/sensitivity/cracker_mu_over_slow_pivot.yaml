# yaml-language-server: $schema=../../../schemas/task.schema.json
# Section 4.1.1: the same job with the gripper pivot slowed to 0.05 rad/s (0.4 rad in ~8 s), mu over-estimated by 18 % (0.85): the box slides out.
# The thesis does not state its pivot speed or length. Its 4.1 planner turns the virtual joint along the
# whole transfer (thesis lines 1343-1347; 'pivoting is activated in two phases, after the lift ... and inside
# the shelf', line 1453), ours turns it in one 1 s gripper pivot. 0.05 rad/s is chosen, not read: at +18 % mu
# the box slides ~6.7 mm/s and leaves the pads after 50 mm, so a drop needs a pivot of ~7.5 s.
kind: task
name: cracker_mu_over_slow_pivot
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7, pivot_speed: 0.05}
jobs:
  - name: pivot
    product: cracker_box_mu_over
    pick: {xyz: [0.84, -0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: left_shelf, layer: bottom, facing: center}
