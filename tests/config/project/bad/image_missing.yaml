# expect: 12:49: grasps[0].pregrasp.image: file not found: 'images/nope.png'
# expect: 13:77: sim.textures.front: file not found: 'front.png'
kind: object
name: image_missing
geometry: {type: box, size: [0.05, 0.06, 0.12]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.06]
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: images/nope.png}
sim: {mass: 0.1, com: [0, 0, 0.06], mu: 0.7, beta_A: 3e5, textures: {front: front.png}}
mass: 0.1
