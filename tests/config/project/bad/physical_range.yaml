# expect: 6:11: geometry: size must be > 0 in every component, got [0.05, -0.06, 0.12]
# expect: 7:5: mu: must be > 0, got -0.2
# expect: 14:13: sim.mass: must be > 0, got 0.0
kind: object
name: physical_range
geometry: {type: box, size: [0.05, -0.06, 0.12]}
mu: -0.2
beta_A: 3e5
com: [0, 0, 0.06]
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: ../objects/images/top.png}
sim: {mass: 0.0, com: [0, 0, 0.06], mu: 0.7, beta_A: 3e5}
mass: 0.1
