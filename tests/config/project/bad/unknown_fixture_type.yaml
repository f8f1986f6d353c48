# expect: 8:12: fixtures[0].type: Input tag 'table' found using 'type' does not match any of the expected tags: 'tray', 'shelf', 'desk', 'box'
kind: cell
name: unknown_fixture_type
robot:
  urdf: ../cells/urdf/arm7.urdf
  home: [0, 0, 0, 0, 0, 0, 0]
fixtures:
  - {type: table, name: t, pose: {xyz: [0, 0, 0]}, size: [1, 1, 1]}
