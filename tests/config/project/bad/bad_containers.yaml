# expect: 11:32: stages[1].fallback[1].skill: unknown skill 'skp'; registered: interpolated_move, pivot_move, planned_move, push, reconnect, release, rub_calibration, skip, slipping_avoidance, visual_servo
# expect: 16:59: stages[2].retry[0].params.runs: must be >= 1, got 0
# expect: 22:15: stages[3].fallback[0].plan: a stage in a fallback or retry cannot declare a planned request; declare it on a stage of the sequence
kind: pipeline
name: bad_containers
stages:
  - {name: to_pregrasp, skill: planned_move, params: {request: R1}}
  - name: push_or_not
    fallback:
      - {name: push, skill: push, params: {distance: 0.03}}
      - {name: no_push, skill: skp, params: {reason: too low}}
    on_failure: continue
  - name: servo_again
    attempts: 3
    retry:
      - {name: servo, skill: visual_servo, params: {runs: 0}}
  - name: odd
    fallback:
      - name: approach
        skill: interpolated_move
        params: {target: grasp}
        plan: {name: R2, motion: free, to: grasp}
      - {name: skip_it, skill: skip, params: {reason: none}}
