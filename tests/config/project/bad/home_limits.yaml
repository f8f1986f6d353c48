# expect: 7:22: robot.home[3]: -2.5 rad is outside iiwa_joint_4's limits [-2, 2] rad
# The arm starts every run at home: a home outside the joint limits is a start no planner accepts.
kind: cell
name: home_limits
robot:
  urdf: ../cells/urdf/arm7.urdf
  home: [0, 0.35, 0, -2.5, 0, 1.2, 0]
