%YAML:1.0
---
m: !!opencv-matrix
   rows: 1
   cols:*2
   dt: d
   data: [E 5., 1., 0.5, 1. ]
