# yaml-language-server: $schema=../../../schemas/task.schema.json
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
# The pre-place backs off 0.25 m, so that P_A (0.21 m deep in the facing) is held in front of the shelf,
# at the place's height (no rise): after the gripper pivot P_A goes straight into the layer, whose entry
# is 5 mm higher than P_A plus its hover (skills/pivot_move.py _fixed_grasp).
# The gripper pivot turns 0.21 rad (the smallest feasible turn, 0.14 rad, would not slide: SLIDING_TURN
# in skills/pivot_move.py); in the plant P_A turns 0.16 rad in the fingers.
kind: task
name: exp1_pa_narrow_shelf
cell: cells/action_cube_exp1.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7, preplace_offset: 0.25, preplace_rise: 0.0}
jobs:
  - name: exp1
    product: P_A
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
    sim_offset: {xyz: [0.008, -0.006, 0], rpy: [0, 0, 0.04]}   # placed by hand: ~1 cm off the rough pose, the servo finds it
