# lab-tiles: the lab (worlds/lab.yaml, the same room, furniture and light) on a patchwork of
# tiles whose brightness differs from tile to tile, with dark grout lines: single tiles and
# grout lines that a 20x20 patch can take for an obstacle in one column while the columns
# beside it, on the same tile, see floor (the simulator's counterpart of the real floors'
# column-by-column errors that the superpixel vote is for; docs/real-rooms.md). Not a built-in
# world: `monoscan sim --world data/worlds/lab-tiles.yaml`.
name: lab-tiles
description: The lab on a patchwork of light and dark tiles with dark grout.
materials:
  # Tiles of 0.3 m whose brightness differs by up to 17 % from tile to tile, with dark grout.
  patchwork_tiles: {type: tiles, color: [0.46, 0.43, 0.39], color2: [0.16, 0.15, 0.14], scale: 0.3, contrast: 1.0, roughness: 0.6}
  carpet: {type: carpet, color: [0.33, 0.30, 0.27], color2: [0.62, 0.58, 0.50], scale: 0.15, contrast: 0.35, roughness: 1.0}
  carpet_box: {type: carpet, color: [0.35, 0.30, 0.25], color2: [0.60, 0.56, 0.47], scale: 0.12, contrast: 0.35, roughness: 1.0}
  wall: {type: paint, color: [0.78, 0.77, 0.72], scale: 0.6, contrast: 0.25}
  shelf_wood: {type: wood, color: [0.50, 0.34, 0.20], color2: [0.30, 0.18, 0.10], scale: 0.25, contrast: 0.5, roughness: 0.6}
  crate_wood: {type: wood, color: [0.62, 0.48, 0.30], color2: [0.40, 0.28, 0.15], scale: 0.1, contrast: 0.5}
  cabinet: {type: metal, color: [0.55, 0.57, 0.58], scale: 0.3, contrast: 0.2, roughness: 0.5}
  table_top: {type: wood, color: [0.70, 0.60, 0.45], color2: [0.50, 0.38, 0.25], scale: 0.2, contrast: 0.3, roughness: 0.5}
  chair_seat: {type: concrete, color: [0.15, 0.20, 0.35], color2: [0.08, 0.10, 0.18], scale: 0.05, contrast: 0.3}
  steel: {type: metal, color: [0.30, 0.30, 0.32], scale: 0.1, contrast: 0.2, roughness: 0.3}
  bin: {type: metal, color: [0.12, 0.35, 0.18], scale: 0.2, contrast: 0.2, roughness: 0.4}
  plant_pot: {type: concrete, color: [0.55, 0.30, 0.20], color2: [0.30, 0.15, 0.10], scale: 0.08, contrast: 0.3}
floor: {material: patchwork_tiles}
walls:
  - {from: [0, 0], to: [10, 0], height: 2.8, thickness: 0.12, material: wall}
  - {from: [10, 0], to: [10, 8], height: 2.8, thickness: 0.12, material: wall}
  - {from: [10, 8], to: [0, 8], height: 2.8, thickness: 0.12, material: wall}
  - {from: [0, 8], to: [0, 0], height: 2.8, thickness: 0.12, material: wall}
boxes:
  - {center: [9.6, 4], size: [0.5, 1.8], height: 1.9, material: shelf_wood}
  - {center: [5, 7.65], size: [1.6, 0.55], height: 0.9, material: cabinet}
  - {center: [0.35, 2], size: [0.5, 0.9], height: 1.2, material: cabinet}
  - {center: [3.2, 5.2], size: [0.6, 0.5], height: 0.35, yaw_deg: 15, material: carpet_box}
  - {center: [7.4, 1.6], size: [0.55, 0.55], height: 0.5, yaw_deg: -25, material: carpet_box}
  - {center: [1.8, 6.6], size: [0.8, 0.6], height: 0.75, yaw_deg: 10, material: crate_wood}
  - {center: [5, 3.6], size: [1.4, 0.8], height: 0.03, z_min: 0.69, material: table_top}
  - {center: [5, 2.85], size: [0.42, 0.42], height: 0.04, yaw_deg: 90, z_min: 0.44, material: chair_seat}
  - {center: [5, 2.655], size: [0.03, 0.42], height: 0.4, yaw_deg: 90, z_min: 0.48, material: chair_seat}
  - {center: [4.3, 4.4], size: [0.42, 0.42], height: 0.04, yaw_deg: -60, z_min: 0.44, material: chair_seat}
  - {center: [4.202, 4.569], size: [0.03, 0.42], height: 0.4, yaw_deg: -60, z_min: 0.48, material: chair_seat}
  - {center: [5.7, 4.4], size: [0.42, 0.42], height: 0.04, yaw_deg: -120, z_min: 0.44, material: chair_seat}
  - {center: [5.798, 4.569], size: [0.03, 0.42], height: 0.4, yaw_deg: -120, z_min: 0.48, material: chair_seat}
  - {center: [2.2, 1.4], size: [1.2, 0.7], height: 0.03, yaw_deg: 90, z_min: 0.69, material: table_top}
  - {center: [2.9, 1.4], size: [0.42, 0.42], height: 0.04, yaw_deg: 180, z_min: 0.44, material: chair_seat}
  - {center: [3.095, 1.4], size: [0.03, 0.42], height: 0.4, yaw_deg: 180, z_min: 0.48, material: chair_seat}
  - {center: [7.6, 5.8], size: [0.42, 0.42], height: 0.04, yaw_deg: 30, z_min: 0.44, material: chair_seat}
  - {center: [7.431, 5.702], size: [0.03, 0.42], height: 0.4, yaw_deg: 30, z_min: 0.48, material: chair_seat}
  - {center: [8.3, 6.6], size: [0.42, 0.42], height: 0.04, yaw_deg: 200, z_min: 0.44, material: chair_seat}
  - {center: [8.483, 6.667], size: [0.03, 0.42], height: 0.4, yaw_deg: 200, z_min: 0.48, material: chair_seat}
cylinders:
  - {center: [4.36, 3.26], radius: 0.022, height: 0.69, material: steel}
  - {center: [4.36, 3.94], radius: 0.022, height: 0.69, material: steel}
  - {center: [5.64, 3.26], radius: 0.022, height: 0.69, material: steel}
  - {center: [5.64, 3.94], radius: 0.022, height: 0.69, material: steel}
  - {center: [5.18, 2.67], radius: 0.011, height: 0.44, material: steel}
  - {center: [4.82, 2.67], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.18, 3.03], radius: 0.011, height: 0.44, material: steel}
  - {center: [4.82, 3.03], radius: 0.011, height: 0.44, material: steel}
  - {center: [4.054, 4.466], radius: 0.011, height: 0.44, material: steel}
  - {center: [4.366, 4.646], radius: 0.011, height: 0.44, material: steel}
  - {center: [4.234, 4.154], radius: 0.011, height: 0.44, material: steel}
  - {center: [4.546, 4.334], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.634, 4.646], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.946, 4.466], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.454, 4.334], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.766, 4.154], radius: 0.011, height: 0.44, material: steel}
  - {center: [2.49, 0.86], radius: 0.022, height: 0.69, material: steel}
  - {center: [1.91, 0.86], radius: 0.022, height: 0.69, material: steel}
  - {center: [2.49, 1.94], radius: 0.022, height: 0.69, material: steel}
  - {center: [1.91, 1.94], radius: 0.022, height: 0.69, material: steel}
  - {center: [3.08, 1.58], radius: 0.011, height: 0.44, material: steel}
  - {center: [3.08, 1.22], radius: 0.011, height: 0.44, material: steel}
  - {center: [2.72, 1.58], radius: 0.011, height: 0.44, material: steel}
  - {center: [2.72, 1.22], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.534, 5.554], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.354, 5.866], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.846, 5.734], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.666, 6.046], radius: 0.011, height: 0.44, material: steel}
  - {center: [8.408, 6.831], radius: 0.011, height: 0.44, material: steel}
  - {center: [8.531, 6.492], radius: 0.011, height: 0.44, material: steel}
  - {center: [8.069, 6.708], radius: 0.011, height: 0.44, material: steel}
  - {center: [8.192, 6.369], radius: 0.011, height: 0.44, material: steel}
  - {center: [8.8, 1], radius: 0.16, height: 0.55, material: bin}
  - {center: [0.6, 5.6], radius: 0.2, height: 0.9, material: plant_pot}
  - {center: [6.8, 3.3], radius: 0.025, height: 1.3, material: steel}
lights:
  ambient: 0.22
  points:
    - {position: [2.5, 2, 2.7], intensity: 2.6, radius: 0.3}
    - {position: [2.5, 6, 2.7], intensity: 2.6, radius: 0.3}
    - {position: [5, 2, 2.7], intensity: 2.6, radius: 0.3}
    - {position: [5, 6, 2.7], intensity: 2.6, radius: 0.3}
    - {position: [7.5, 2, 2.7], intensity: 2.6, radius: 0.3}
    - {position: [7.5, 6, 2.7], intensity: 2.6, radius: 0.3}
ceiling: {height: 2.8, color: [0.85, 0.85, 0.82]}
start: {pose: [1.2, 4.0, -20]}
waypoints: [[1.2, 4.0], [3.6, 2.6], [6.6, 2.2], [8.6, 3.2], [8.2, 5.0], [6.4, 6.4], [3.6, 6.6], [2.6, 4.0]]
