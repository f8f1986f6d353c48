# expect: 6:4: YAML error: expected <block end>, but found '<block mapping start>'
kind: object
name: syntax_error
grasps:
  - name: top
   pose: {xyz: [0, 0, 0.1]}
