# expect: 12:14: jobs[0].product: unknown product 'cereal'; products: box
# expect: 18:22: jobs[1].place.fixture: unknown fixture 'fridge'; fixtures: tray, shelf, desk
# expect: 22:36: jobs[2].place.layer: unknown layer 'middle' of shelf 'shelf'; layers: low, high
# expect: 26:49: jobs[3].place.facing: unknown facing 'z' of layer 'low'; facings: a, b, c
kind: task
name: bad_refs
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [../objects]
jobs:
  - name: one
    product: cereal
    pick: {xyz: [0.5, 0, 0.04]}
    place: {fixture: shelf, layer: high, facing: b}
  - name: two
    product: box
    pick: {xyz: [0.5, 0, 0.04]}
    place: {fixture: fridge}
  - name: three
    product: box
    pick: {xyz: [0.5, 0, 0.04]}
    place: {fixture: shelf, layer: middle, facing: a}
  - name: four
    product: box
    pick: {xyz: [0.5, 0, 0.04]}
    place: {fixture: shelf, layer: low, facing: z}
