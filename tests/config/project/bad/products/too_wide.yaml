# A box 12 cm across its left/right faces: the gripper opens 11 cm.
kind: object
name: too_wide
geometry: {type: box, size: [0.05, 0.12, 0.14]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.07]
mass: 0.12
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.115], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.265], rpy: [-1.5707963, 1.5707963, 0]}, image: ../../objects/images/top.png}
sim: {mass: 0.12, com: [0, 0, 0.07], mu: 0.7, beta_A: 3e5}
