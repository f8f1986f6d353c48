# yaml-language-server: $schema=../../../../schemas/object.schema.json
kind: object
name: box
geometry: {type: box, size: [0.05, 0.06, 0.12]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.06]
mass: 0.1
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [-1.5707963, 1.5707963, 0]}
    pregrasp:
      pose: {xyz: [0, 0, 0.25], rpy: [-1.5707963, 1.5707963, 0]}
      image: images/top.png
sim:
  mass: 0.1
  com: [0, 0, 0.06]
  mu: 0.72
  beta_A: 3.1e5
  textures: {front: textures/front.png}
