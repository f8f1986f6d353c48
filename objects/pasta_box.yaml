# yaml-language-server: $schema=../schemas/object.schema.json
kind: object
name: pasta_box
description: "Spaghetti, 500 g"
geometry:
  type: box
  size: [0.04, 0.075, 0.24]        # depth x, width y, height z [m]; frame at the bottom-face centre, x out of the front
mu: 0.8                     # what the controller believes (table 4.6)
beta_A: 4e+05             # [N s/m^3]
com: [0, 0, 0.12]          # estimated centre of mass [m], object frame
mass: 0.5                  # estimated mass [kg]
grasps:
  - name: top
    # fingers close along the object's y; approach from above, near the top edge
    pose: {xyz: [0, 0, 0.215], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp:
      pose: {xyz: [0, 0, 0.365], rpy: [-1.5707963, 1.5707963, 0]}
      image: images/pasta_box/top.png
      depth: images/pasta_box/top.depth.png
  - name: front
    # approach the label face horizontally, above the centre of mass
    pose: {xyz: [0, 0, 0.18], rpy: [1.5707963, 0, 3.1415927]}
    pregrasp:
      pose: {xyz: [0.12, 0, 0.18], rpy: [1.5707963, 0, 3.1415927]}
      image: images/pasta_box/front.png
      depth: images/pasta_box/front.depth.png
sim:                         # the truth: only the simulator reads this block
  mass: 0.52                 # [kg]
  com: [0.002, 0, 0.115]  # x off the hanging line: gravity twists it
  mu: 0.82
  beta_A: 4.1e+05
  textures:
    front: textures/pasta_box/front.png
    back: textures/pasta_box/back.png
    left: textures/pasta_box/left.png
    right: textures/pasta_box/right.png
    top: textures/pasta_box/top.png
