%YAML:1.0
---
# The NYU Depth v2 Kinect colour camera (fx 518.8579, fy 519.4696, cx 325.5824, cy 253.7362),
# the intrinsics given with ../shared/data/rgbd/nyu-basement/. NYU's distortion terms are not
# given with those frames; this file models none. The mounting comes from the floor plane in
# the depth images (`monoscan import rgbd`).
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 518.8579, 0., 325.5824, 0., 519.4696, 253.7362, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
