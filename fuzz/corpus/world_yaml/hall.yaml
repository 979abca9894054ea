# hall: an exhibition hall (14 x 10 m) with easels and chairs on thin legs (1-3 cm), plinths
# (one tiled like the floor) and a counter.
name: hall
description: An exhibition hall with easels, rows of chairs on thin legs and plinths.
materials:
  tiles: {type: tiles, color: [0.58, 0.55, 0.50], color2: [0.35, 0.33, 0.30], scale: 0.4, contrast: 0.35, roughness: 0.4}
  plinth_tiles: {type: tiles, color: [0.56, 0.54, 0.50], color2: [0.36, 0.34, 0.30], scale: 0.3, contrast: 0.35, roughness: 0.5}
  plinth_white: {type: paint, color: [0.85, 0.85, 0.83], scale: 0.3, contrast: 0.15}
  wall: {type: concrete, color: [0.62, 0.61, 0.58], color2: [0.35, 0.35, 0.33], scale: 0.5, contrast: 0.3}
  easel_wood: {type: wood, color: [0.65, 0.50, 0.32], color2: [0.45, 0.32, 0.18], scale: 0.03, contrast: 0.4}
  board: {type: paint, color: [0.90, 0.90, 0.88], scale: 0.3, contrast: 0.1}
  chair_seat: {type: concrete, color: [0.45, 0.10, 0.10], color2: [0.25, 0.05, 0.05], scale: 0.05, contrast: 0.3}
  steel: {type: metal, color: [0.25, 0.25, 0.27], scale: 0.1, contrast: 0.2, roughness: 0.3}
  counter: {type: wood, color: [0.35, 0.25, 0.18], color2: [0.20, 0.13, 0.08], scale: 0.2, contrast: 0.4}
  plant_pot: {type: concrete, color: [0.30, 0.30, 0.30], color2: [0.15, 0.15, 0.15], scale: 0.08, contrast: 0.3}
floor: {material: tiles}
walls:
  - {from: [0, 0], to: [14, 0], height: 3.5, thickness: 0.2, material: wall}
  - {from: [14, 0], to: [14, 10], height: 3.5, thickness: 0.2, material: wall}
  - {from: [14, 10], to: [0, 10], height: 3.5, thickness: 0.2, material: wall}
  - {from: [0, 10], to: [0, 0], height: 3.5, thickness: 0.2, material: wall}
boxes:
  - {center: [3.09, 3], size: [0.03, 0.8], height: 0.6, z_min: 0.75, material: board}
  - {center: [3.09, 7], size: [0.03, 0.8], height: 0.6, z_min: 0.75, material: board}
  - {center: [5.91, 5], size: [0.03, 0.8], height: 0.6, yaw_deg: 180, z_min: 0.75, material: board}
  - {center: [9, 2.59], size: [0.03, 0.8], height: 0.6, yaw_deg: 90, z_min: 0.75, material: board}
  - {center: [9.5, 7.41], size: [0.03, 0.8], height: 0.6, yaw_deg: -90, z_min: 0.75, material: board}
  - {center: [11.91, 5], size: [0.03, 0.8], height: 0.6, yaw_deg: 180, z_min: 0.75, material: board}
  - {center: [5.5, 8.6], size: [0.42, 0.42], height: 0.04, yaw_deg: -90, z_min: 0.44, material: chair_seat}
  - {center: [5.5, 8.795], size: [0.03, 0.42], height: 0.4, yaw_deg: -90, z_min: 0.48, material: chair_seat}
  - {center: [6.1, 8.6], size: [0.42, 0.42], height: 0.04, yaw_deg: -90, z_min: 0.44, material: chair_seat}
  - {center: [6.1, 8.795], size: [0.03, 0.42], height: 0.4, yaw_deg: -90, z_min: 0.48, material: chair_seat}
  - {center: [6.7, 8.6], size: [0.42, 0.42], height: 0.04, yaw_deg: -90, z_min: 0.44, material: chair_seat}
  - {center: [6.7, 8.795], size: [0.03, 0.42], height: 0.4, yaw_deg: -90, z_min: 0.48, material: chair_seat}
  - {center: [7.3, 8.6], size: [0.42, 0.42], height: 0.04, yaw_deg: -90, z_min: 0.44, material: chair_seat}
  - {center: [7.3, 8.795], size: [0.03, 0.42], height: 0.4, yaw_deg: -90, z_min: 0.48, material: chair_seat}
  - {center: [5.5, 7.9], size: [0.42, 0.42], height: 0.04, yaw_deg: -90, z_min: 0.44, material: chair_seat}
  - {center: [5.5, 8.095], size: [0.03, 0.42], height: 0.4, yaw_deg: -90, z_min: 0.48, material: chair_seat}
  - {center: [6.1, 7.9], size: [0.42, 0.42], height: 0.04, yaw_deg: -90, z_min: 0.44, material: chair_seat}
  - {center: [6.1, 8.095], size: [0.03, 0.42], height: 0.4, yaw_deg: -90, z_min: 0.48, material: chair_seat}
  - {center: [6.7, 7.9], size: [0.42, 0.42], height: 0.04, yaw_deg: -90, z_min: 0.44, material: chair_seat}
  - {center: [6.7, 8.095], size: [0.03, 0.42], height: 0.4, yaw_deg: -90, z_min: 0.48, material: chair_seat}
  - {center: [7.3, 7.9], size: [0.42, 0.42], height: 0.04, yaw_deg: -90, z_min: 0.44, material: chair_seat}
  - {center: [7.3, 8.095], size: [0.03, 0.42], height: 0.4, yaw_deg: -90, z_min: 0.48, material: chair_seat}
  - {center: [1.5, 5], size: [0.42, 0.42], height: 0.04, z_min: 0.44, material: chair_seat}
  - {center: [1.305, 5], size: [0.03, 0.42], height: 0.4, z_min: 0.48, material: chair_seat}
  - {center: [12.5, 8.8], size: [0.42, 0.42], height: 0.04, yaw_deg: 225, z_min: 0.44, material: chair_seat}
  - {center: [12.638, 8.938], size: [0.03, 0.42], height: 0.4, yaw_deg: 225, z_min: 0.48, material: chair_seat}
  - {center: [7, 1.2], size: [0.42, 0.42], height: 0.04, yaw_deg: 120, z_min: 0.44, material: chair_seat}
  - {center: [7.098, 1.031], size: [0.03, 0.42], height: 0.4, yaw_deg: 120, z_min: 0.48, material: chair_seat}
  - {center: [7, 4.8], size: [0.8, 0.8], height: 0.9, material: plinth_tiles}
  - {center: [11, 3.8], size: [0.6, 0.6], height: 1, yaw_deg: 30, material: plinth_white}
  - {center: [2, 8.8], size: [1.8, 0.6], height: 0.9, material: counter}
  - {center: [12, 1.5], size: [1.6, 0.7], height: 0.03, z_min: 0.69, material: counter}
cylinders:
  - {center: [3.05, 3.3], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [3.05, 2.7], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [2.55, 3], radius: 0.014, height: 1.45, material: easel_wood}
  - {center: [3.05, 7.3], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [3.05, 6.7], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [2.55, 7], radius: 0.014, height: 1.45, material: easel_wood}
  - {center: [5.95, 4.7], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [5.95, 5.3], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [6.45, 5], radius: 0.014, height: 1.45, material: easel_wood}
  - {center: [8.7, 2.55], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [9.3, 2.55], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [9, 2.05], radius: 0.014, height: 1.45, material: easel_wood}
  - {center: [9.8, 7.45], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [9.2, 7.45], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [9.5, 7.95], radius: 0.014, height: 1.45, material: easel_wood}
  - {center: [11.95, 4.7], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [11.95, 5.3], radius: 0.014, height: 1.55, material: easel_wood}
  - {center: [12.45, 5], radius: 0.014, height: 1.45, material: easel_wood}
  - {center: [5.32, 8.78], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.68, 8.78], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.32, 8.42], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.68, 8.42], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.92, 8.78], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.28, 8.78], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.92, 8.42], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.28, 8.42], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.52, 8.78], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.88, 8.78], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.52, 8.42], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.88, 8.42], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.12, 8.78], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.48, 8.78], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.12, 8.42], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.48, 8.42], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.32, 8.08], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.68, 8.08], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.32, 7.72], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.68, 7.72], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.92, 8.08], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.28, 8.08], radius: 0.011, height: 0.44, material: steel}
  - {center: [5.92, 7.72], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.28, 7.72], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.52, 8.08], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.88, 8.08], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.52, 7.72], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.88, 7.72], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.12, 8.08], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.48, 8.08], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.12, 7.72], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.48, 7.72], radius: 0.011, height: 0.44, material: steel}
  - {center: [1.32, 4.82], radius: 0.011, height: 0.44, material: steel}
  - {center: [1.32, 5.18], radius: 0.011, height: 0.44, material: steel}
  - {center: [1.68, 4.82], radius: 0.011, height: 0.44, material: steel}
  - {center: [1.68, 5.18], radius: 0.011, height: 0.44, material: steel}
  - {center: [12.5, 9.055], radius: 0.011, height: 0.44, material: steel}
  - {center: [12.755, 8.8], radius: 0.011, height: 0.44, material: steel}
  - {center: [12.245, 8.8], radius: 0.011, height: 0.44, material: steel}
  - {center: [12.5, 8.545], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.246, 1.134], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.934, 0.954], radius: 0.011, height: 0.44, material: steel}
  - {center: [7.066, 1.446], radius: 0.011, height: 0.44, material: steel}
  - {center: [6.754, 1.266], radius: 0.011, height: 0.44, material: steel}
  - {center: [11.26, 1.21], radius: 0.022, height: 0.69, material: steel}
  - {center: [11.26, 1.79], radius: 0.022, height: 0.69, material: steel}
  - {center: [12.74, 1.21], radius: 0.022, height: 0.69, material: steel}
  - {center: [12.74, 1.79], radius: 0.022, height: 0.69, material: steel}
  - {center: [4.5, 1.2], radius: 0.02, height: 1.8, material: steel}
  - {center: [10.5, 9.3], radius: 0.2, height: 0.4, material: plant_pot}
lights:
  ambient: 0.25
  points:
    - {position: [2.5, 2.5, 3.3], intensity: 4, radius: 0.4}
    - {position: [2.5, 7.5, 3.3], intensity: 4, radius: 0.4}
    - {position: [7, 2.5, 3.3], intensity: 4, radius: 0.4}
    - {position: [7, 7.5, 3.3], intensity: 4, radius: 0.4}
    - {position: [11.5, 2.5, 3.3], intensity: 4, radius: 0.4}
    - {position: [11.5, 7.5, 3.3], intensity: 4, radius: 0.4}
ceiling: {height: 3.5, color: [0.75, 0.75, 0.74]}
start: {pose: [1.2, 1.2, 30]}
waypoints: [[1.2, 1.2], [4.5, 5.0], [7.5, 6.5], [10.5, 5.5], [13.0, 3.0], [8.0, 3.6], [5.0, 2.0]]
