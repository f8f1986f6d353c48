# yaml-language-server: $schema=../../schemas/pipeline.schema.json
# Take a product off its shelf facing and stand it on the tray: the chain of 4.5 the other way
# round (R1 to the pre-grasp in front of the facing, R2 in, R3 up off the board, R4 to the
# pre-place above the tray, R5 down onto it with whatever pivoting Algorithm 1 finds useful).
# A product in a facing stands where the planogram says: no visual servo, and nothing to push.
kind: pipeline
name: shelf_to_tray
stages:
  - name: to_pregrasp
    skill: planned_move
    params: {request: R1}
    plan: {name: R1, motion: free, to: pregrasp, clearance: true}
  - name: approach
    skill: interpolated_move
    params: {target: grasp, speed: 0.05}
    plan: {name: R2, motion: free, to: grasp}
  - {name: close, skill: slipping_avoidance, params: {k_s: 1.1, dynamic_filter: thesis}}
  - name: lift
    skill: interpolated_move
    params: {target: lift, speed: 0.05}
    plan: {name: R3, motion: held, to: lift}
  - name: to_preplace
    skill: reconnect
    params: {request: R4, alpha: 3.0}
    plan: {name: R4, motion: pivot_aware, to: preplace, clearance: true, defer_vertical_pivot: true}
  - name: place
    skill: planned_move
    params: {request: R5}
    plan: {name: R5, motion: pivot_aware, to: place, retreat_check: true, replan_previous: true}
  - {name: release, skill: release}
