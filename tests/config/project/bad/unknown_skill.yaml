# expect: 6:26: stages[1].skill: unknown skill 'teleport'; registered:
kind: pipeline
name: unknown_skill
stages:
  - {name: to_pregrasp, skill: planned_move, params: {request: R1}}
  - {name: magic, skill: teleport}
