# yaml-language-server: $schema=../../schemas/object.schema.json
# P_B lying on its back, label up, its top towards the robot (section 4.4.4): the same box, grasps and
# physics as P_B.yaml; only its reference views differ, captured lying as in experiment 4 with
#   shelfbot objects capture P_B_on_back --library examples/objects \
#     --task examples/tasks/pick_and_place/exp4_pb_upside_down.yaml --job exp4
# (standing, the tray is under another face and the pre-grasp views are other images).
kind: object
name: P_B_on_back
description: "P_B lying on its back, label up (thesis 4.4.4)"
geometry:
  type: box
  size: [0.06, 0.075, 0.19]        # depth x, width y, height z [m]; frame at the bottom-face centre, x out of the front
mu: 0.82                     # what the controller believes (table 4.6)
beta_A: 4.4e+05             # [N s/m^3]
com: [0, 0, 0.095]          # estimated centre of mass [m], object frame
mass: 0.25                  # estimated mass [kg]
grasps:
  - name: top
    # fingers close along the object's y; approach from above, near the top edge
    pose: {xyz: [0, 0, 0.165], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp:
      pose: {xyz: [0, 0, 0.315], rpy: [-1.5707963, 1.5707963, 0]}
      image: images/P_B_on_back/top.png
      depth: images/P_B_on_back/top.depth.png
  - name: front
    # approach the label face horizontally, above the centre of mass
    pose: {xyz: [0, 0, 0.1425], rpy: [1.5707963, 0, 3.1415927]}
    pregrasp:
      pose: {xyz: [0.12, 0, 0.1425], rpy: [1.5707963, 0, 3.1415927]}
      image: images/P_B_on_back/front.png
      depth: images/P_B_on_back/front.depth.png
sim:                         # the truth: only the simulator reads this block
  mass: 0.25                 # [kg]
  com: [0.004, -0.004, 0.092]  # x off the hanging line: gravity twists it
  mu: 0.8
  beta_A: 4.2e+05
  textures:
    front: ../../objects/textures/P_B/front.png
    back: ../../objects/textures/P_B/back.png
    left: ../../objects/textures/P_B/left.png
    right: ../../objects/textures/P_B/right.png
    top: ../../objects/textures/P_B/top.png
