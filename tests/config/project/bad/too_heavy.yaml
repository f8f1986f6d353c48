# expect: 11:14: jobs[0].product: product 'too_heavy' cannot be picked with cell 'test_cell' (see its errors)
# expect-file: products/too_heavy.yaml:8:7: mass: 1.35 kg needs k_s m g = 1.1 * 1.35 * 9.81 = 14.6 N of friction, but two pads hold at most 2 mu max_force = 2 * 0.7 * 10 = 14 N (cell 'test_cell')
kind: task
name: too_heavy
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/grip.yaml
products: [products/too_heavy.yaml]
jobs:
  - name: one
    pick: {xyz: [0.5, 0, 0.04]}
    product: too_heavy
    place: {fixture: desk}
