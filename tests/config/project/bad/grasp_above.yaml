# expect: 11:14: jobs[0].product: product 'above' cannot be picked with cell 'test_cell' (see its errors)
# expect-file: products/above.yaml:11:11: grasps[0].pose: grasp point [0, 0, 0.19] lies 0.05 m above the product's top: the pads would close on nothing
kind: task
name: grasp_above
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [products/above.yaml]
jobs:
  - name: one
    pick: {xyz: [0.5, 0, 0.04]}
    product: above
    place: {fixture: desk}
