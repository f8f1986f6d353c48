# yaml-language-server: $schema=../schemas/object.schema.json
kind: object
name: P_B
description: "Product P_B of the thesis (table 4.6): taller, heavier box"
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
      image: images/P_B/top.png
      depth: images/P_B/top.depth.png
  - name: front
    # approach the label face horizontally, above the centre of mass
    pose: {xyz: [0, 0, 0.1425], rpy: [1.5707963, 0, 3.1415927]}
    pregrasp:
      pose: {xyz: [0.12, 0, 0.1425], rpy: [1.5707963, 0, 3.1415927]}
      image: images/P_B/front.png
      depth: images/P_B/front.depth.png
sim:                         # the truth: only the simulator reads this block
  mass: 0.25                 # [kg]
  com: [0.004, -0.004, 0.092]  # x off the hanging line: gravity twists it
  mu: 0.8
  beta_A: 4.2e+05
  textures:
    front: textures/P_B/front.png
    back: textures/P_B/back.png
    left: textures/P_B/left.png
    right: textures/P_B/right.png
    top: textures/P_B/top.png
