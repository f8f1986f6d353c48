# yaml-language-server: $schema=../../../schemas/pipeline.schema.json
# Reliability experiment (4.1.1, table 4.1): pick and lift as in the execution phase of 4.3.2, then the
# request R4, which examples/reliability_experiment.py fills with its tool-axis motion program, played
# through the reconnection (4.9) with the modality of every sample. No release stage: it judges a place
# (facing, tilt) and this product is not placed; the run opens the fingers before going home.
kind: pipeline
name: reliability
stages:
  - {name: to_pregrasp, skill: planned_move, params: {request: R1}}
  - {name: approach, skill: interpolated_move, params: {target: grasp, speed: 0.05}}
  - {name: close, skill: slipping_avoidance, params: {k_s: 1.1, k_d: 10.0, p_d: 7.0, z_d: 250.0}}
  - {name: lift, skill: interpolated_move, params: {target: lift, speed: 0.05}}
  - {name: motions, skill: reconnect, params: {request: R4, alpha: 3.0}}
