# yaml-language-server: $schema=../schemas/object.schema.json
kind: object
name: P_A
description: "Product P_A of the thesis (table 4.6): light box"
geometry:
  type: box
  size: [0.05, 0.07, 0.14]        # depth x, width y, height z [m]; frame at the bottom-face centre, x out of the front
mu: 0.68                     # what the controller believes (table 4.6)
beta_A: 2.5e+05             # [N s/m^3]
com: [0, 0, 0.07]          # estimated centre of mass [m], object frame
mass: 0.12                 # estimated mass [kg]
grasps:
  - name: top
    # fingers close along the object's y; approach from above, near the top edge
    pose: {xyz: [0, 0, 0.115], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp:
      pose: {xyz: [0, 0, 0.265], rpy: [-1.5707963, 1.5707963, 0]}
      image: images/P_A/top.png
      depth: images/P_A/top.depth.png
  - name: front
    # approach the label face horizontally, above the centre of mass
    pose: {xyz: [0, 0, 0.105], rpy: [1.5707963, 0, 3.1415927]}
    pregrasp:
      pose: {xyz: [0.12, 0, 0.105], rpy: [1.5707963, 0, 3.1415927]}
      image: images/P_A/front.png
      depth: images/P_A/front.depth.png
sim:                         # the truth: only the simulator reads this block
  mass: 0.12                 # [kg]
  com: [0.003, 0.003, 0.068]  # x off the hanging line: gravity twists it
  mu: 0.7
  beta_A: 2.6e+05
  textures:
    front: textures/P_A/front.png
    back: textures/P_A/back.png
    left: textures/P_A/left.png
    right: textures/P_A/right.png
    top: textures/P_A/top.png
