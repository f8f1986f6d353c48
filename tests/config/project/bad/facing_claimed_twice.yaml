# expect: 16:12: jobs[1].place: facing 'a' of layer 'high' of shelf 'shelf' is already claimed by job 'first' (jobs[0])
# expect: 24:12: jobs[3].place: the top of 'desk' is already claimed by job 'desk_first' (jobs[2])
kind: task
name: facing_claimed_twice
cell: ../cells/cell.yaml
pipeline: ../tasks/pipelines/pipe.yaml
products: [../objects]
jobs:
  - name: first
    product: box
    pick: {xyz: [0.5, 0, 0.04]}
    place: {fixture: shelf, layer: high, facing: a}
  - name: second
    product: box
    pick: {xyz: [0.5, 0.1, 0.04]}
    place: {fixture: shelf, layer: high, facing: a}
  - name: desk_first
    product: box
    pick: {xyz: [0.5, -0.1, 0.04]}
    place: {fixture: desk}
  - name: desk_second
    product: box
    pick: {xyz: [0.5, -0.1, 0.04]}
    place: {fixture: desk}
