# expect: 6:5: mu: expected a number, got 'high'
# expect: 7:9: beta_A: expected a number, got a list of 2
kind: object
name: wrong_type
geometry: {type: box, size: [0.05, 0.06, 0.12]}
mu: high
beta_A: [1, 2]
com: [0, 0, 0.06]
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: ../objects/images/top.png}
sim: {mass: 0.1, com: [0, 0, 0.06], mu: 0.7, beta_A: 3e5}
mass: 0.1
