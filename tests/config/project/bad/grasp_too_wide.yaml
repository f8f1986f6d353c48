# expect: 11:14: jobs[0].product: product 'too_wide' cannot be picked with cell 'test_cell' (see its errors)
# expect-file: products/too_wide.yaml:11:11: grasps[0].pose: the pads close across the left/right faces, 0.12 m apart: wider than cell 'test_cell' opens (gripper.max_width 0.11 m)
kind: task
name: grasp_too_wide
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [products/too_wide.yaml]
jobs:
  - name: one
    pick: {xyz: [0.5, 0, 0.04]}
    product: too_wide
    place: {fixture: desk}
