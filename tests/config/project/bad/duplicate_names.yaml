# expect: 10:3: grasps: grasp names must be unique; repeated: top
# expect: 18:1: mu: duplicate key 'mu'
kind: object
name: duplicate_names
geometry: {type: box, size: [0.05, 0.06, 0.12]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.06]
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: ../objects/images/top.png}
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: ../objects/images/top.png}
sim: {mass: 0.1, com: [0, 0, 0.06], mu: 0.7, beta_A: 3e5}
# a key written twice is an error too, never silently the last one
mu: 0.8
mass: 0.1
