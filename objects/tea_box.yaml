# yaml-language-server: $schema=../schemas/object.schema.json
kind: object
name: tea_box
description: "Tea bags, 20 pcs"
geometry:
  type: box
  size: [0.065, 0.07, 0.125]        # depth x, width y, height z [m]; frame at the bottom-face centre, x out of the front
mu: 0.75                     # what the controller believes (table 4.6)
beta_A: 3e+05             # [N s/m^3]
com: [0, 0, 0.0625]          # estimated centre of mass [m], object frame
mass: 0.05                   # estimated mass [kg]
grasps:
  - name: top
    # fingers close along the object's y; approach from above, near the top edge
    pose: {xyz: [0, 0, 0.1], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp:
      pose: {xyz: [0, 0, 0.25], rpy: [-1.5707963, 1.5707963, 0]}
      image: images/tea_box/top.png
      depth: images/tea_box/top.depth.png
  - name: front
    # approach the label face horizontally, above the centre of mass
    pose: {xyz: [0, 0, 0.0938], rpy: [1.5707963, 0, 3.1415927]}
    pregrasp:
      pose: {xyz: [0.12, 0, 0.0938], rpy: [1.5707963, 0, 3.1415927]}
      image: images/tea_box/front.png
      depth: images/tea_box/front.depth.png
sim:                         # the truth: only the simulator reads this block
  mass: 0.06                 # [kg]
  com: [-0.003, 0, 0.06]  # x off the hanging line: gravity twists it
  mu: 0.74
  beta_A: 3.1e+05
  textures:
    front: textures/tea_box/front.png
    back: textures/tea_box/back.png
    left: textures/tea_box/left.png
    right: textures/tea_box/right.png
    top: textures/tea_box/top.png
