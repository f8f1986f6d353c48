# expect: 12:12: jobs[0].place: the box (size [0.05, 0.06, 0.12] m) placed in facing 'b' of layer 'low' of shelf 'shelf' would be 50 mm inside the board of layer 'high' of shelf 'shelf'
# expect: 15:11: jobs[1].pick: the box (size [0.05, 0.06, 0.12] m) at its pick pose would be 40 mm inside the tray 'tray'
kind: task
name: inside_fixture
cell: ../cells/low_shelf.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [../objects]
jobs:
  - name: too_tall_for_the_layer
    product: box
    pick: {xyz: [0.5, 0, 0.04]}
    place: {fixture: shelf, layer: low, facing: b}
  - name: picked_inside_the_tray
    product: box
    pick: {xyz: [0.5, 0.1, 0.0]}
    place: {fixture: desk}
