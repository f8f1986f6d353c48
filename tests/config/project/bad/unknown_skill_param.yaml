# expect: 6:49: stages[0].params.gian: unknown key 'gian'; did you mean 'gain'?
# expect: 7:57: stages[1].params.request: request 'R9' is not planned by this pipeline; it plans: R1, R2, R3, R4, R5
kind: pipeline
name: unknown_skill_param
stages:
  - {name: servo, skill: visual_servo, params: {gian: 0.5}}
  - {name: move, skill: planned_move, params: {request: R9}}
  - {name: servo2, skill: visual_servo, params: {runs: 3}}
