# yaml-language-server: $schema=../../../schemas/task.schema.json
# Section 4.4.4: P_B lying on its back, label up and its top towards the robot, onto the top layer of
# the right shelf. The thesis' plan: a grasp with the camera upside down, fixed grasp throughout. P_B's
# front grasp here comes from above, through the label face, 4.75 cm from the centre of mass; the
# wrist turns the box upright in slipping avoidance.
kind: task
name: exp4_pb_upside_down
cell: ../../../cells/action_cube.yaml
pipeline: ../../../tasks/pipelines/pick_and_place.yaml
products: [../../../objects, ../../objects]
planner: {planner: RRTConnect, selection: first_feasible, workers: 1, seed: 7}
jobs:
  - name: exp4
    product: P_B
    pick: {xyz: [0.935, 0.0, 0.07], rpy: [0, -1.5707963, 0]}
    place: {fixture: right_shelf, layer: top, facing: center}
    sim_offset: {xyz: [0, 0.006, 0.008], rpy: [-0.03, 0, 0]}   # ~1 cm off the rough pose on the tray (object x is vertical here)
