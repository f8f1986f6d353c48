# P_A with its grasp and pre-grasp 5 cm above the top: the pads would close on air.
kind: object
name: above
geometry: {type: box, size: [0.05, 0.07, 0.14]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.07]
mass: 0.12
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.19], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.34], rpy: [-1.5707963, 1.5707963, 0]}, image: ../../objects/images/top.png}
sim: {mass: 0.12, com: [0, 0, 0.07], mu: 0.7, beta_A: 3e5}
