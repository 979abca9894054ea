# garden: a 7 x 7 m walled garden for unsupervised terrain classification (Zeltner,
# docs/cluster.md): a lawn with tall grass and bushes that sway when the robot's fan blows on
# them, and rigid look-alikes (a hedge trimmed against the wall, rocks, tree trunks). The
# robot carries a Kinect v2-like RGB-D + infrared sensor (rgbd_ir).
name: garden
description: A walled lawn with tall grass, bushes, a hedge on the wall, rocks and tree trunks.
materials:
  lawn: {type: grass, color: [0.22, 0.40, 0.12], color2: [0.14, 0.28, 0.08], scale: 0.05, contrast: 0.45, roughness: 1.0, ir_reflectance: 0.55}
  tall_grass: {type: grass, color: [0.25, 0.43, 0.14], color2: [0.40, 0.46, 0.16], scale: 0.03, contrast: 0.6, roughness: 1.0, vegetation: true, ir_reflectance: 0.75}
  bush: {type: grass, color: [0.12, 0.34, 0.10], color2: [0.06, 0.20, 0.05], scale: 0.08, contrast: 0.6, roughness: 1.0, vegetation: true, ir_reflectance: 0.70}
  hedge: {type: grass, color: [0.09, 0.22, 0.12], color2: [0.04, 0.12, 0.06], scale: 0.14, contrast: 0.35, roughness: 1.0, ir_reflectance: 0.40}
  rock: {type: concrete, color: [0.48, 0.46, 0.42], color2: [0.30, 0.29, 0.27], scale: 0.06, contrast: 0.4, roughness: 0.9, ir_reflectance: 0.35}
  bark: {type: wood, color: [0.30, 0.20, 0.12], color2: [0.18, 0.11, 0.06], scale: 0.05, contrast: 0.5, roughness: 1.0, ir_reflectance: 0.30}
  stone_wall: {type: tiles, color: [0.58, 0.52, 0.44], color2: [0.36, 0.33, 0.30], scale: 0.25, contrast: 0.35, roughness: 0.9, ir_reflectance: 0.45}
floor: {material: lawn}
walls:
  - {from: [0, 0], to: [7, 0], height: 1.2, thickness: 0.3, material: stone_wall}
  - {from: [7, 0], to: [7, 7], height: 1.2, thickness: 0.3, material: stone_wall}
  - {from: [7, 7], to: [0, 7], height: 1.2, thickness: 0.3, material: stone_wall}
  - {from: [0, 7], to: [0, 0], height: 1.2, thickness: 0.3, material: stone_wall}
  # the hedge trimmed flat against the north and east walls: rigid, green, solid to depth
  - {from: [0.5, 6.7], to: [6.5, 6.7], height: 1.1, thickness: 0.3, material: hedge}
  - {from: [6.7, 1.0], to: [6.7, 6.0], height: 1.1, thickness: 0.3, material: hedge}
boxes:
  # tall grass patches (traversable, they move under the fan)
  - {center: [2.0, 2.6], size: [1.2, 0.6], height: 0.45, yaw_deg: 10, material: tall_grass}
  - {center: [4.8, 4.6], size: [0.8, 1.0], height: 0.5, yaw_deg: -20, material: tall_grass}
  - {center: [1.4, 5.3], size: [1.0, 0.5], height: 0.4, yaw_deg: 30, material: tall_grass}
  # rocks (rigid)
  - {center: [4.2, 1.6], size: [0.5, 0.4], height: 0.3, yaw_deg: 25, material: rock}
  - {center: [3.0, 5.4], size: [0.4, 0.35], height: 0.25, yaw_deg: -15, material: rock}
  - {center: [5.7, 3.0], size: [0.45, 0.5], height: 0.35, yaw_deg: 5, material: rock}
cylinders:
  # bushes (traversable, they move under the fan)
  - {center: [3.4, 3.6], radius: 0.35, height: 0.7, material: bush}
  - {center: [5.6, 1.4], radius: 0.3, height: 0.6, material: bush}
  - {center: [0.9, 3.9], radius: 0.3, height: 0.65, material: bush}
  # tree trunks (rigid)
  - {center: [2.4, 4.4], radius: 0.12, height: 2.5, material: bark}
  - {center: [5.2, 5.8], radius: 0.15, height: 2.5, material: bark}
  - {center: [1.0, 1.2], radius: 0.1, height: 2.5, material: bark}
lights:
  ambient: 0.45
  points:
    - {position: [3.5, 3.5, 6.0], intensity: 14.0, radius: 0.6}
camera: {width: 320, height: 240, hfov_deg: 70, k1: 0.0, height_m: 0.7, pitch_deg: 20}
render: {depth_min_m: 0.5, depth_max_m: 4.5, range_max_m: 5.0}
rgbd_ir: {colour_margin: [0.0, 0.08], ir_gain: 0.6, fan_sway_m: 0.08, fan_falloff_m: 1.5, fan_patch_px: 8}
start: {pose: [0.9, 0.6, 60]}
waypoints: [[0.9, 0.6], [2.9, 1.6], [4.0, 2.6], [6.0, 2.2], [6.1, 4.0], [4.0, 5.9], [2.0, 6.2], [0.6, 4.8], [2.0, 3.4], [0.6, 2.0]]
