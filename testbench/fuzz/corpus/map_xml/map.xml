<?xml version="1.0"?>
<opencv_storage>
<map_x type_id="opencv-matrix">
  <rows>2</rows>
  <cols>3</cols>
  <dt>f</dt>
  <data>
    0. 1.5 2. 0.25 1. 1.75</data></map_x>
<map_y type_id="opencv-matrix">
  <rows>2</rows>
  <cols>3</cols>
  <dt>f</dt>
  <data>
    0. 0. 0.5 1. 1. 1.</data></map_y>
</opencv_storage>
