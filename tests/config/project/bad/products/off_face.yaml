# Grasps whose pads miss their faces: too near the top edge, and tilted.
kind: object
name: off_face
geometry: {type: box, size: [0.05, 0.07, 0.14]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.07]
mass: 0.12
grasps:
  - name: near_edge
    pose: {xyz: [0, 0, 0.135], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.285], rpy: [-1.5707963, 1.5707963, 0]}, image: ../../objects/images/top.png}
  - name: tilted
    pose: {xyz: [0, 0, 0.1], rpy: [-1.0471976, 1.5707963, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.25], rpy: [-1.0471976, 1.5707963, 0]}, image: ../../objects/images/top.png}
sim: {mass: 0.12, com: [0, 0, 0.07], mu: 0.7, beta_A: 3e5}
