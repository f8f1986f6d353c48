# yaml-language-server: $schema=../../schemas/pipeline.schema.json
# The execution phase of thesis section 4.3.2, stage by stage. Each moving stage declares in `plan:`
# what the task planner plans for it: the chain R1..R5 of 4.5, each request from where the one
# before ended, for every grasp candidate (then the 4.3 selection).
kind: pipeline
name: pick_and_place
stages:
  - name: to_pregrasp
    skill: planned_move
    params: {request: R1}
    plan: {name: R1, motion: free, to: pregrasp, clearance: true, spread_check: true}
  - {name: servo, skill: visual_servo, params: {gain: 0.8, runs: 3, tolerance: 0.001}}
  - name: approach
    skill: interpolated_move
    params: {target: grasp, speed: 0.05}
    plan: {name: R2, motion: free, to: grasp}
  # C_d of (3.52): thesis = k_d 10, z_d 250, p_d 7; deployed = the author's p + F(s) (FACTS), less force, more turn
  - {name: close, skill: slipping_avoidance, params: {k_s: 1.1, dynamic_filter: thesis}}
  - name: lift
    skill: interpolated_move
    params: {target: lift, speed: 0.05}
    plan: {name: R3, motion: held, to: lift}
  # R4 swinging a vertical object would leave no room for R5: the pivot is left to R5 (4.5)
  - name: to_preplace
    skill: reconnect
    params: {request: R4, alpha: 3.0}
    plan: {name: R4, motion: pivot_aware, to: preplace, clearance: true, defer_vertical_pivot: true}
  - name: place
    skill: planned_move
    params: {request: R5}
    plan: {name: R5, motion: pivot_aware, to: place, retreat_check: true, replan_previous: true}
  - {name: release, skill: release}
  - {name: push, skill: push, params: {distance: 0.03}}
