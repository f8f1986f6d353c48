# yaml-language-server: $schema=../../../../../schemas/pipeline.schema.json
kind: pipeline
name: pipe
stages:
  - {name: to_pregrasp, skill: planned_move, params: {request: R1}}
  - {name: servo, skill: visual_servo, params: {gain: 0.5}}
