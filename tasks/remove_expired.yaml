# yaml-language-server: $schema=../schemas/task.schema.json
# Take expired products off their facings and put them back on the tray (the refill the other
# way round). Each pick pose is where the product stands in its facing, the facing's place
# frame in the world (runner.config.fixture.Shelf.T_world_slot: the footprint's centre on the
# board, x out of the front): left_shelf faces -y (yaw -pi/2), right_shelf +y (yaw pi/2). Each
# product goes to its own spot on the tray's top, its front towards the robot: the back row
# first, so that no hand reaches past a product standing in front.
kind: task
name: remove_expired
cell: ../cells/action_cube.yaml
pipeline: pipelines/shelf_to_tray.yaml
products: [../objects]
planner:
  planner: RRTConnect
  selection: first_feasible
  workers: 1
  seed: 7
  lift_height: 0.04   # off the board only: a layer of the right shelf is 21 cm high
jobs:
  - name: pa_off_right_bottom    # right_shelf, layer bottom, facing left
    product: P_A
    pick: {xyz: [0.50667, -0.53, 0.10], rpy: [0, 0, 1.5707963]}
    place: {fixture: pick_tray, at: {xyz: [0.07, -0.10, 0], rpy: [0, 0, 3.1415927]}}
  - name: pb_off_left_top        # left_shelf, layer top, facing center
    product: P_B
    pick: {xyz: [0.30, 0.53, 0.45], rpy: [0, 0, -1.5707963]}
    place: {fixture: pick_tray, at: {xyz: [0.07, 0.10, 0], rpy: [0, 0, 3.1415927]}}
  - name: tea_off_right_top      # right_shelf, layer top, facing left
    product: tea_box
    pick: {xyz: [0.50667, -0.53, 0.58], rpy: [0, 0, 1.5707963]}
    place: {fixture: pick_tray, at: {xyz: [-0.06, -0.10, 0], rpy: [0, 0, 3.1415927]}}
  - name: crackers_off_left_bottom  # left_shelf, layer bottom, facing right
    product: cracker_box
    pick: {xyz: [0.50667, 0.53, 0.10], rpy: [0, 0, -1.5707963]}
    place: {fixture: pick_tray, at: {xyz: [-0.06, 0.10, 0], rpy: [0, 0, 3.1415927]}}
