# expect: 2:1: kind: missing 'kind'; one of: object, cell, pipeline, task
name: no_kind
