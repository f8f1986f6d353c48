# expect: 5:3: stages: stage names must be unique; repeated: move
kind: pipeline
name: duplicate_stage
stages:
  - {name: move, skill: planned_move, params: {request: R1}}
  - {name: move, skill: planned_move, params: {request: R4}}
