# expect: 12:35: grasps[0].pose.rpy: needs at least 3 values, got 2
# expect: 13:22: grasps[0].pregrasp.pose: give either rpy or quat, not both
# expect: 16:7: grasps[1].pose: quat must be a unit quaternion [w, x, y, z]; its norm is 1.414
kind: object
name: bad_pose
geometry: {type: box, size: [0.05, 0.06, 0.12]}
mu: 0.7
beta_A: 3e5
com: [0, 0, 0.06]
grasps:
  - name: top
    pose: {xyz: [0, 0, 0.1], rpy: [0, 0]}
    pregrasp: {pose: {xyz: [0, 0, 0.2], rpy: [0, 0, 0], quat: [1, 0, 0, 0]}, image: ../objects/images/top.png}
  - name: side
    pose:
      xyz: [0, 0, 0.1]
      quat: [1, 1, 0, 0]
    pregrasp: {pose: {xyz: [0, 0, 0.2]}, image: ../objects/images/top.png}
sim: {mass: 0.1, com: [0, 0, 0.06], mu: 0.7, beta_A: 3e5}
mass: 0.1
