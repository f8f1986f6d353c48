# expect: 7:6: com: [0.0, 0.0, 0.5] lies outside the product geometry
kind: object
name: com_outside
geometry: {type: box, size: [0.05, 0.06, 0.12]}
mu: 0.7
beta_A: 3e5
com: [0.0, 0.0, 0.5]
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: ../objects/images/top.png}
sim: {mass: 0.1, com: [0, 0, 0.06], mu: 0.7, beta_A: 3e5}
mass: 0.1
