# expect: 5:9: robot.urdf: file not found: 'urdf/missing.urdf'
kind: cell
name: urdf_missing
robot:
  urdf: urdf/missing.urdf
  home: [0, 0, 0]
