# 1.35 kg: 2 mu max_force = 14 N holds its 13.2 N weight, not 1.1 times it.
kind: object
name: too_heavy
geometry: {type: box, size: [0.05, 0.07, 0.14]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.07]
mass: 1.35
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.115], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.265], rpy: [-1.5707963, 1.5707963, 0]}, image: ../../objects/images/top.png}
sim: {mass: 1.35, com: [0, 0, 0.07], mu: 0.7, beta_A: 3e5}
