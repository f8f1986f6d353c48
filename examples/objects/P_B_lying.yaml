# yaml-language-server: $schema=../../schemas/object.schema.json
# P_B knocked over (section 4.4.3): the same box and physics as P_B.yaml, with a grasp for the box lying
# on its label, its top towards the robot. It is P_B's "top" grasp turned half a turn about the approach
# axis: the horizontal approach through the top face then carries the eye-in-hand camera above the
# gripper instead of into the tray. Held near its top, the lifted box hangs upright, label out, once it
# may pivot (the vertical object pivot of Algorithm 1, lines 10-13).
kind: object
name: P_B_lying
description: "P_B lying on its label (thesis 4.4.3)"
geometry:
  type: box
  size: [0.06, 0.075, 0.19]
mu: 0.82
beta_A: 4.4e+05
com: [0, 0, 0.095]
mass: 0.25
grasps:
  - name: top_camera_up
    pose: {xyz: [0, 0, 0.165], rpy: [1.5707963, 1.5707963, 0]}
    pregrasp:
      pose: {xyz: [0, 0, 0.315], rpy: [1.5707963, 1.5707963, 0]}
      image: images/P_B_lying/top_camera_up.png
sim:
  mass: 0.25
  com: [0.004, -0.004, 0.092]  # x off the hanging line: gravity twists it
  mu: 0.8
  beta_A: 4.2e+05
  textures:
    front: ../../objects/textures/P_B/front.png
    back: ../../objects/textures/P_B/back.png
    left: ../../objects/textures/P_B/left.png
    right: ../../objects/textures/P_B/right.png
    top: ../../objects/textures/P_B/top.png
