%YAML:1.0
---
m: !!opencv-matrix
   rows: 2
   cols: 2
   dt: d
   data: [ 0., 1., 0.5, 1. ]
