%YAML:1.0
---
map_x: !!opencv-matrix
   rows: 2
   cols: 3
   dt: f
   data: [ 0., 1.5, 2., 0.25, 1., 1.75 ]
map_y: !!opencv-matrix
   rows: 2
   cols: 3
   dt: f
   data: [ 0., 0., 0.5, 1., .Nan, 1. ]
