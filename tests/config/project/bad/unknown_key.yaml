# expect: 5:1: descripton: unknown key 'descripton'; did you mean 'description'?
# expect: 14:18: sim.mas: unknown key 'mas'; did you mean 'mass'?
kind: object
name: unknown_key
descripton: a typo
geometry: {type: box, size: [0.05, 0.06, 0.12]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.06]
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: ../objects/images/top.png}
sim: {mass: 0.1, mas: 2, com: [0, 0, 0.06], mu: 0.7, beta_A: 3e5}
mass: 0.1
