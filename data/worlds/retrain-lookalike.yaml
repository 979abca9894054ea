# retrain-lookalike: the same room and wooden floor as retrain-carpet.yaml without the carpet;
# instead, from x = 6 on, six more crates and cabinets of the same materials as the three of the
# first half stand along the route. New objects that look like the old ones: the retraining
# trigger should not fire.
# Not a built-in world (docs/selfsup-experiments.md): a 12 x 4 m room driven along its middle,
# y = 2, from x = 1 to x = 11 (30 frames at 0.3 m/s, one a second, reach x = 9.7).
name: retrain-lookalike
description: The retrain-carpet room without the carpet, with six more look-alike obstacles.
materials:
  wood_floor: {type: wood, color: [0.55, 0.42, 0.28], color2: [0.38, 0.27, 0.16], scale: 0.18, contrast: 0.35, roughness: 0.7}
  rug: {type: carpet, color: [0.12, 0.22, 0.45], color2: [0.30, 0.40, 0.62], scale: 0.10, contrast: 0.35, roughness: 1.0}
  wall: {type: paint, color: [0.80, 0.79, 0.74], scale: 0.6, contrast: 0.2}
  crate: {type: wood, color: [0.62, 0.30, 0.20], color2: [0.42, 0.18, 0.10], scale: 0.1, contrast: 0.4}
  cabinet: {type: metal, color: [0.30, 0.42, 0.30], scale: 0.3, contrast: 0.2, roughness: 0.5}
floor: {material: wood_floor}
walls:
  - {from: [0, 0], to: [12, 0], height: 2.6, thickness: 0.12, material: wall}
  - {from: [12, 0], to: [12, 4], height: 2.6, thickness: 0.12, material: wall}
  - {from: [12, 4], to: [0, 4], height: 2.6, thickness: 0.12, material: wall}
  - {from: [0, 4], to: [0, 0], height: 2.6, thickness: 0.12, material: wall}
boxes:
  - {center: [2.6, 1.0], size: [0.5, 0.5], height: 0.5, yaw_deg: 10, material: crate}
  - {center: [3.6, 3.0], size: [0.6, 0.4], height: 0.6, yaw_deg: -15, material: cabinet}
  - {center: [5.0, 1.1], size: [0.45, 0.45], height: 0.45, yaw_deg: 30, material: crate}
  - {center: [6.6, 2.9], size: [0.5, 0.5], height: 0.5, yaw_deg: -20, material: crate}
  - {center: [7.4, 1.0], size: [0.6, 0.4], height: 0.6, yaw_deg: 15, material: cabinet}
  - {center: [8.4, 2.7], size: [0.45, 0.45], height: 0.45, yaw_deg: 40, material: crate}
  - {center: [9.2, 1.2], size: [0.5, 0.5], height: 0.5, yaw_deg: 5, material: cabinet}
  - {center: [10.2, 2.9], size: [0.6, 0.45], height: 0.55, yaw_deg: -30, material: crate}
  - {center: [11.0, 1.3], size: [0.45, 0.45], height: 0.45, yaw_deg: 20, material: cabinet}
lights:
  ambient: 0.22
  points:
    - {position: [2, 2, 2.5], intensity: 2.4, radius: 0.3}
    - {position: [5, 2, 2.5], intensity: 2.4, radius: 0.3}
    - {position: [8, 2, 2.5], intensity: 2.4, radius: 0.3}
    - {position: [11, 2, 2.5], intensity: 2.4, radius: 0.3}
ceiling: {height: 2.6, color: [0.85, 0.85, 0.82]}
start: {pose: [1.0, 2.0, 0]}
waypoints: [[1.0, 2.0], [11.2, 2.0]]
