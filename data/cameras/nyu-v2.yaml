%YAML:1.0
---
# The NYU Depth v2 Kinect colour camera, the intrinsics the NYU toolbox gives (distortion left
# out: the shared basement frames are already registered and undistorted as distributed). The
# mounting is not part of this file: `monoscan import rgbd` derives it from the floor plane in
# the depth images.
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
