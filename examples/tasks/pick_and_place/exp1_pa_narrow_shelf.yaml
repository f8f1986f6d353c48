# Section 4.4.1: P_A from the tray (8 cm left of its centre, where the shipped task picks it: from the
# centre the executor's interpolated lift runs out of IK), label towards the robot, into the centre facing of the
# narrow bottom layer of the right shelf. The thesis' plan: R5 = (gripper pivot, fixed grasp). Here the
# gripper pivot is in R4: a level front grasp of the upright P_A is out of reach at the pre-place in this
# cell, so the gripper turns before it gets there (runner/planning/preplace.py).
kind: task
name: exp1_pa_narrow_shelf
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7}
jobs:
  - name: exp1
    product: P_A
    pick: {xyz: [0.84, 0.08, 0.04], rpy: [0, 0, 3.1415927]}
    place: {fixture: right_shelf, layer: bottom, facing: center}
    sim_offset: {xyz: [0.008, -0.006, 0], rpy: [0, 0, 0.04]}   # placed by hand: ~1 cm off the rough pose, the servo finds it
