# expect: 7:9: robot.home: has 2 values but the engine drives 7 arm joints (iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4, iiwa_joint_5, iiwa_joint_6, iiwa_joint_7)
# expect: 8:16: robot.grasp_frame: frame 'tcp' is not in arm7.urdf
kind: cell
name: home_length
robot:
  urdf: ../cells/urdf/arm7.urdf
  home: [0, 0]
  grasp_frame: tcp
