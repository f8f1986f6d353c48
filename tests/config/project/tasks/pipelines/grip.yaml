# yaml-language-server: $schema=../../../../../schemas/pipeline.schema.json
kind: pipeline
name: grip
stages:
  - {name: to_pregrasp, skill: planned_move, params: {request: R1}}
  - {name: close, skill: slipping_avoidance, params: {k_s: 1.1}}
