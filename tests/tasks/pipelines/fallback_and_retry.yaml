# yaml-language-server: $schema=../../../schemas/pipeline.schema.json
# pick_and_place with two containers, for the end-to-end test of tests/execution: the servo in a
# retry whose single runs are too short to converge from the rough pose (each attempt starts
# where the one before stopped), and a fallback whose first alternative asks a precision the
# camera cannot give (0.01 mm), so its second, a skip with a reason, is taken.
kind: pipeline
name: fallback_and_retry
stages:
  - name: to_pregrasp
    skill: planned_move
    params: {request: R1}
    plan: {name: R1, motion: free, to: pregrasp, clearance: true, spread_check: true}
  - name: servo_until_close
    attempts: 4
    retry:
      - name: servo
        skill: visual_servo
        params: {gain: 0.8, runs: 1, timeout: 1.5, tolerance: 0.001}
  - name: refine_or_not
    fallback:
      - {name: refine, skill: visual_servo, params: {runs: 1, timeout: 1.0, tolerance: 0.00001}}
      - {name: as_is, skill: skip, params: {reason: "1 mm is enough for the approach"}}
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
