# expect: 7:10: backend: unknown backend 'ros2'; registered: sim
kind: cell
name: unknown_backend
robot:
  urdf: ../cells/urdf/arm7.urdf
  home: [0, 0, 0, 0, 0, 0, 0]
backend: ros2
