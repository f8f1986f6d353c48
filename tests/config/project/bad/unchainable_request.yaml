# expect: 10:65: stages[0].plan.retreat_check: only a request to the place checks it
# expect: 14:40: stages[1].plan.to: a held motion before any request to the grasp: nothing is held yet
# expect: 17:23: stages[2].params.request: request 'R9' is not planned by this pipeline; it plans: R1, R3
kind: pipeline
name: unchainable_request
stages:
  - name: to_pregrasp
    skill: planned_move
    params: {request: R1}
    plan: {name: R1, motion: free, to: pregrasp, retreat_check: true}
  - name: lift
    skill: interpolated_move
    params: {target: lift, request: R3}
    plan: {name: R3, motion: held, to: lift}
  - name: place
    skill: planned_move
    params: {request: R9}
