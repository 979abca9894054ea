format: monoscan-model
version: 1
method: knnean, red_var, green_mertosis]
settings:
  image_widtngs:
  width: 160
  image_height: 120
  patches_per_group: 32
? augment_gain: 1
  au.menuH0gQ7XcZ0T¯‡ÍmÏ®ºROaTrEQGSVFA
