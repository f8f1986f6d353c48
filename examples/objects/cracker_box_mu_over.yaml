# yaml-language-server: $schema=../../schemas/object.schema.json
# Section 4.1.1 sensitivity: cracker_box.yaml with the controller's mu over-estimated by 18 %, the
# thesis' own numbers (0.85 instead of 0.72). Only the controller-side mu differs; sim: is cracker_box's.
kind: object
name: cracker_box_mu_over
description: "Crackers, 250 g"
geometry:
  type: box
  size: [0.055, 0.08, 0.2]        # depth x, width y, height z [m]; frame at the bottom-face centre, x out of the front
mu: 0.85                     # what the controller believes: 0.72 over-estimated by 18 % (4.1.1)
beta_A: 3.5e+05             # [N s/m^3]
com: [0, 0, 0.1]          # estimated centre of mass [m], object frame
mass: 0.25                # estimated mass [kg]
grasps:
  - name: top
    # fingers close along the object's y; approach from above, near the top edge
    pose: {xyz: [0, 0, 0.175], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp:
      pose: {xyz: [0, 0, 0.325], rpy: [-1.5707963, 1.5707963, 0]}
      image: ../../objects/images/cracker_box/top.png
      depth: ../../objects/images/cracker_box/top.depth.png
  - name: front
    # approach the label face horizontally, above the centre of mass
    pose: {xyz: [0, 0, 0.15], rpy: [1.5707963, 0, 3.1415927]}
    pregrasp:
      pose: {xyz: [0.12, 0, 0.15], rpy: [1.5707963, 0, 3.1415927]}
      image: ../../objects/images/cracker_box/front.png
      depth: ../../objects/images/cracker_box/front.depth.png
sim:                         # the truth: only the simulator reads this block
  mass: 0.28                 # [kg]
  com: [-0.003, 0.002, 0.098]  # x off the hanging line: gravity twists it
  mu: 0.71
  beta_A: 3.4e+05
  textures:
    front: ../../objects/textures/cracker_box/front.png
    back: ../../objects/textures/cracker_box/back.png
    left: ../../objects/textures/cracker_box/left.png
    right: ../../objects/textures/cracker_box/right.png
    top: ../../objects/textures/cracker_box/top.png
