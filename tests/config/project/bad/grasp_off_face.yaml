# expect: 12:14: jobs[0].product: product 'off_face' cannot be picked with cell 'test_cell' (see its errors)
# expect-file: products/off_face.yaml:11:11: grasps[0].pose: the pads' contact patch (radius 8.7 mm at gripper.max_force) overhangs the top edge of the left/right faces by 3.7 mm; keep the grasp point 8.7 mm inside the faces
# expect-file: products/off_face.yaml:14:11: grasps[1].pose: the closing axis (grasp z) is 30 deg off the normal of the left/right faces; the pads need two opposite faces square to it (within 5 deg)
kind: task
name: grasp_off_face
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [products/off_face.yaml]
jobs:
  - name: one
    pick: {xyz: [0.5, 0, 0.04]}
    product: off_face
    place: {fixture: desk}
