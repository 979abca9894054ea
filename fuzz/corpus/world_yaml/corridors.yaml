# corridors: office corridors, walls parallel or orthogonal except one 45-degree wall at the
# east end, doors whose colour is close to the carpet, and a dark stretch (x = 6..12 m) where the
# ceiling lights are out.
name: corridors
description: An L of office corridors with doors, a 45-degree end wall and a dark stretch.
materials:
  carpet: {type: carpet, color: [0.24, 0.26, 0.29], color2: [0.40, 0.42, 0.45], scale: 0.2, contrast: 0.3, roughness: 1.0}
  door: {type: paint, color: [0.26, 0.27, 0.30], scale: 0.4, contrast: 0.2, roughness: 0.7}
  carpet_box: {type: carpet, color: [0.25, 0.26, 0.31], color2: [0.42, 0.42, 0.47], scale: 0.15, contrast: 0.3}
  wall: {type: wallpaper, color: [0.80, 0.78, 0.72], color2: [0.70, 0.67, 0.60], scale: 0.12, contrast: 0.4}
  cabinet: {type: metal, color: [0.50, 0.52, 0.54], scale: 0.3, contrast: 0.2, roughness: 0.5}
  bin: {type: metal, color: [0.15, 0.15, 0.16], scale: 0.2, contrast: 0.2, roughness: 0.4}
  steel: {type: metal, color: [0.45, 0.45, 0.47], scale: 0.1, contrast: 0.2, roughness: 0.3}
floor: {material: carpet}
walls:
  - {from: [0, 0], to: [18.5, 0], height: 2.7, thickness: 0.12, material: wall}
  - {from: [18.5, 0], to: [20.7, 2.2], height: 2.7, thickness: 0.12, material: wall}
  - {from: [0, 2.2], to: [10, 2.2], height: 2.7, thickness: 0.12, material: wall}
  - {from: [12.2, 2.2], to: [20.7, 2.2], height: 2.7, thickness: 0.12, material: wall}
  - {from: [0, 0], to: [0, 2.2], height: 2.7, thickness: 0.12, material: wall}
  - {from: [10, 2.2], to: [10, 14], height: 2.7, thickness: 0.12, material: wall}
  - {from: [12.2, 2.2], to: [12.2, 14], height: 2.7, thickness: 0.12, material: wall}
  - {from: [10, 14], to: [12.2, 14], height: 2.7, thickness: 0.12, material: wall}
boxes:
  - {center: [2.5, 0.085], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [6, 0.085], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [9, 0.085], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [14, 0.085], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [17, 0.085], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [4, 2.115], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [15.5, 2.115], size: [0.9, 0.05], height: 2.05, material: door}
  - {center: [10.085, 5], size: [0.05, 0.9], height: 2.05, material: door}
  - {center: [10.085, 9], size: [0.05, 0.9], height: 2.05, material: door}
  - {center: [10.085, 12.5], size: [0.05, 0.9], height: 2.05, material: door}
  - {center: [12.115, 7], size: [0.05, 0.9], height: 2.05, material: door}
  - {center: [7.5, 1.85], size: [0.5, 0.4], height: 0.8, material: cabinet}
  - {center: [11.6, 10.5], size: [0.5, 0.5], height: 0.45, yaw_deg: 10, material: carpet_box}
cylinders:
  - {center: [13.2, 0.35], radius: 0.15, height: 0.5, material: bin}
  - {center: [16, 1.9], radius: 0.02, height: 1.1, material: steel}
lights:
  ambient: 0.14
  points:
    - {position: [1.5, 1.1, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [4.5, 1.1, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [13.5, 1.1, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [16.5, 1.1, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [19, 1.1, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [11.1, 5, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [11.1, 8, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [11.1, 11, 2.6], intensity: 2.2, radius: 0.15}
    - {position: [11.1, 13.2, 2.6], intensity: 2.2, radius: 0.15}
ceiling: {height: 2.7, color: [0.80, 0.80, 0.78]}
start: {pose: [1.0, 1.1, 0]}
waypoints: [[1.0, 1.1], [11.1, 1.1], [11.1, 12.8], [11.1, 1.1], [18.0, 1.1]]
