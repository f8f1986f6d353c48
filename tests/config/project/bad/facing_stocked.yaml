# expect: 10:5: stock[1]: facing 'b' of layer 'low' of shelf 'shelf' is already stocked with box (stock[0])
# expect: 15:12: jobs[0].place: facing 'b' of layer 'low' of shelf 'shelf' is already stocked with box (stock[0])
kind: task
name: facing_stocked
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [../objects]
stock:
  - {product: box, fixture: shelf, layer: low, facing: b}
  - {product: box, fixture: shelf, layer: low, facing: b}
jobs:
  - name: into_stock
    product: box
    pick: {xyz: [0.5, 0, 0.04]}
    place: {fixture: shelf, layer: low, facing: b}
