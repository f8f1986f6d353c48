# yaml-language-server: $schema=../../../schemas/task.schema.json
# Section 4.4.3: P_B knocked over, lying on its label with its top towards the robot, onto the top
# layer of the right shelf between two facings already stocked, slightly tilted. The thesis' plan:
# R5 = (vertical object pivot with the arm still, fixed grasp) - line 13 of Algorithm 1. R4 keeps the
# grasp of the lift, so the box reaches the pre-place horizontal and swings upright there, in R5.
# The lift is raised so the box, held near its top, clears the tray.
kind: task
name: exp3_pb_knocked_over
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7, lift_height: 0.2}
stock:
  - {product: P_A, fixture: right_shelf, layer: top, facing: left}
  - {product: P_A, fixture: right_shelf, layer: top, facing: right}
jobs:
  - name: exp3
    product: P_B_lying
    pick: {xyz: [0.935, 0.0, 0.07], rpy: [0, 1.5707963, 3.1415927]}
    place: {fixture: right_shelf, layer: top, facing: center, tilt: 0.1}
    sim_offset: {xyz: [0, 0.008, 0.006], rpy: [0.03, 0, 0]}   # ~1 cm off the rough pose on the tray (object x is vertical here)
