# expect: 7:9: robot.urdf: Pinocchio cannot load no_limit.urdf: Joint [iiwa_joint_2] is of type REVOLUTE but it does not specify limits; joint xml is not initialized correctly
# Whatever Pinocchio refuses, validate refuses too, in the parser's own words (run loads it the same way).
kind: cell
name: urdf_rejected
robot:
  home: [0, 0, 0, 0, 0, 0, 0]
  urdf: urdf/no_limit.urdf
