# expect: 18:22: sim.pad.material.shear_modulus: must be > 0, got -300000.0
# expect: 20:20: sim.pad.finger_spread: must be < 0.5, got 0.7
# expect: 22:5: sim.tactile.gian: unknown key 'gian'; valid keys: rate, force_noise, torque_noise, bias_drift, force_gain, torque_gain, cross_talk, origin_offset
kind: cell
name: sim_truth
robot:
  urdf: ../cells/urdf/arm7.urdf
  home: [0, 0, 0, 0, 0, 0, 0]
  arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4,
               iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  hand_links: [wsg_finger_left, wsg_finger_right]
  pad_links: [wsg_finger_left, wsg_finger_right]
  acceleration_limits: [3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0]
sim:
  pad:
    material:
      shear_modulus: -3.0e+5
    k: 3.6
    finger_spread: 0.7
  tactile:
    gian: 1.0
fixtures: []
