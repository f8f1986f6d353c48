# expect: 3:1: mu: missing required field 'mu'
# expect: 12:6: sim.mass: missing required field 'mass'
kind: object
name: missing_field
geometry: {type: box, size: [0.05, 0.06, 0.12]}
beta_A: 3e5
com: [0, 0, 0.06]
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: ../objects/images/top.png}
sim: {com: [0, 0, 0.06], mu: 0.7, beta_A: 3e5}
mass: 0.1
