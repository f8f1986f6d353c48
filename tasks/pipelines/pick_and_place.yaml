# yaml-language-server: $schema=../../schemas/pipeline.schema.json
# The execution phase of thesis section 4.3.2, stage by stage.
kind: pipeline
name: pick_and_place
stages:
  - {name: to_pregrasp, skill: planned_move, params: {request: R1}}
  - {name: servo, skill: visual_servo, params: {gain: 0.8, runs: 3, tolerance: 0.001}}
  - {name: approach, skill: interpolated_move, params: {target: grasp, speed: 0.05}}
  # C_d of (3.52): thesis = k_d 10, z_d 250, p_d 7; deployed = the author's p + F(s) (FACTS), less force, more turn
  - {name: close, skill: slipping_avoidance, params: {k_s: 1.1, dynamic_filter: thesis}}
  - {name: lift, skill: interpolated_move, params: {target: lift, speed: 0.05}}
  - {name: to_preplace, skill: reconnect, params: {request: R4, alpha: 3.0}}
  - {name: place, skill: planned_move, params: {request: R5}}
  - {name: release, skill: release}
  - {name: push, skill: push, params: {distance: 0.03}}
