# corridors-wide: the corridors of Taylor et al.'s Fig. 9 in small: an east-west corridor
# 2.5 times as wide (5.5 m) as the north-south one (2.2 m), with a 45-degree wall cutting its
# south-east corner. Not built in: `monoscan sim --world worlds/corridors-wide.yaml`.
name: corridors-wide
description: A 5.5 m wide corridor with a 45-degree corner wall and a 2.2 m corridor off it.
materials:
  carpet: {type: carpet, color: [0.24, 0.26, 0.29], color2: [0.40, 0.42, 0.45], scale: 0.2, contrast: 0.3, roughness: 1.0}
  door: {type: paint, color: [0.26, 0.27, 0.30], scale: 0.4, contrast: 0.2, roughness: 0.7}
  wall: {type: wallpaper, color: [0.80, 0.78, 0.72], color2: [0.70, 0.67, 0.60], scale: 0.12, contrast: 0.4}
  cabinet: {type: metal, color: [0.50, 0.52, 0.54], scale: 0.3, contrast: 0.2, roughness: 0.5}
floor: {material: carpet}
walls:
  - {from: [0, 0], to: [12, 0], height: 2.7, thickness: 0.12, material: wall}
  - {from: [12, 0], to: [15, 3], height: 2.7, thickness: 0.12, material: wall}
  - {from: [15, 3], to: [15, 5.5], height: 2.7, thickness: 0.12, material: wall}
  - {from: [0, 5.5], to: [6, 5.5], height: 2.7, thickness: 0.12, material: wall}
  - {from: [8.2, 5.5], to: [15, 5.5], height: 2.7, thickness: 0.12, material: wall}
  - {from: [0, 0], to: [0, 5.5], height: 2.7, thickness: 0.12, material: wall}
  - {from: [6, 5.5], to: [6, 13], height: 2.7, thickness: 0.12, material: wall}
  - {from: [8.2, 5.5], to: [8.2, 13], height: 2.7, thickness: 0.12, material: wall}
  - {from: [6, 13], to: [8.2, 13], height: 2.7, thickness: 0.12, material: wall}
boxes:
  - {center: [3, 0.085], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [9, 0.085], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [6.085, 9], size: [0.05, 0.9], height: 2.05, material: door}
  - {center: [4, 5.2], size: [0.5, 0.4], height: 0.8, material: cabinet}
lights:
  ambient: 0.16
  points:
    - {position: [2, 2.75, 2.6], intensity: 2.4, radius: 0.15}
    - {position: [6, 2.75, 2.6], intensity: 2.4, radius: 0.15}
    - {position: [10, 2.75, 2.6], intensity: 2.4, radius: 0.15}
    - {position: [13, 3.5, 2.6], intensity: 2.4, radius: 0.15}
    - {position: [7.1, 7.5, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [7.1, 11, 2.6], intensity: 2.2, radius: 0.15}
ceiling: {height: 2.7, color: [0.80, 0.80, 0.78]}
start: {pose: [1.2, 1.4, 0]}
waypoints: [[1.2, 1.4], [11.0, 1.4], [13.2, 3.6], [13.2, 4.4], [7.1, 4.4], [7.1, 12.0], [7.1, 4.4], [1.2, 4.4]]
