# yaml-language-server: $schema=../../../schemas/pipeline.schema.json
# shelf_to_tray with the transfer planned by the planner of 4.1 (the product hanging vertical all
# the way, the modality switch at 0.01 rad/s in the loop), for tests/execution.
kind: pipeline
name: vertical_transfer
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
  - name: transfer
    skill: reconnect
    params: {request: RV, alpha: 3.0}
    plan: {name: RV, motion: vertical_object, to: place}
  - {name: release, skill: release}
