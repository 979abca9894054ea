<?xml version="1.0"?>
<opencv_storage>
<image_width>160</image_width>
<image_height>120</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    200. 0. 80. 0. 200. 60. 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>5</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    0. 0. 0. 0. 0.</data></distortion_coefficients>
<mount_height_m>2.9999999999999999e-01</mount_height_m>
<mount_pitch_deg>15.</mount_pitch_deg>
</opencv_storage>
