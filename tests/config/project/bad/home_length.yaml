# expect: 7:9: robot.home: has 2 values but the URDF has 3 arm joints (j1, j2, j3)
# expect: 8:16: robot.grasp_frame: frame 'tcp' is not in the URDF
kind: cell
name: home_length
robot:
  urdf: ../cells/urdf/arm3.urdf
  home: [0, 0]
  grasp_frame: tcp
