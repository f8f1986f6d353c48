# Section 4.4.1: P_A from the tray (8 cm left of its centre, where the shipped task picks it: from the
# centre the executor's interpolated lift runs out of IK), label towards the robot, into the centre facing of the
# narrow bottom layer of the right shelf. The thesis' plan: R4 fixed grasp (m_41 = 0), R5 = (gripper pivot
# m_51 = 1, fixed grasp m_52 = 0).
# The cell is examples/cells/action_cube_exp1.yaml, not cells/action_cube.yaml: in the shipped cell the
# shelf stands so close to the iiwa that a level grasp of the upright P_A cannot reach the bottom layer's
# pre-place within the joint limits (the gripper then has to turn in R4), and its bottom layer lets the
# level hand in. The thesis' mobile base parks in front of the shelf; the variant puts the shelf where the
# level pre-place is reachable and makes the bottom layer narrow and deep enough that the level wrist does
# not fit under the board above, the physical reason for the thesis' gripper pivot at the pre-place.
# The pre-place backs off 0.25 m, so that P_A (0.21 m deep in the facing) is held in front of the shelf.
# Not yet as the thesis: the turn Algorithm 1 finds is small (0.047 rad, the smallest feasible), and in the
# plant P_A turns with the gripper instead of sliding (0.006 rad in the fingers; the strict xfail in
# tests/examples/test_pick_and_place.py). Narrower or deeper layers, that would need a larger turn, leave
# RRTConnect without a path into the layer within its budget.
kind: task
name: exp1_pa_narrow_shelf
cell: cells/action_cube_exp1.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7, preplace_offset: 0.25}
jobs:
  - name: exp1
    product: P_A
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
    sim_offset: {xyz: [0.008, -0.006, 0], rpy: [0, 0, 0.04]}   # placed by hand: ~1 cm off the rough pose, the servo finds it
