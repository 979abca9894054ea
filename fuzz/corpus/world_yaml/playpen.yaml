# playpen: a small enclosed area (3 x 4 m, 0.6 m high panels) with a few objects, inside a
# room, for localization.
name: playpen
description: A 3 x 4 m pen with low panels, a box, a bin, a thin post and a carpet-covered crate.
materials:
  carpet: {type: carpet, color: [0.30, 0.27, 0.22], color2: [0.55, 0.50, 0.42], scale: 0.12, contrast: 0.35, roughness: 1.0}
  crate_carpet: {type: carpet, color: [0.32, 0.27, 0.21], color2: [0.52, 0.48, 0.40], scale: 0.10, contrast: 0.35}
  panel: {type: paint, color: [0.75, 0.74, 0.70], scale: 0.5, contrast: 0.2}
  room_wall: {type: paint, color: [0.65, 0.68, 0.70], scale: 0.6, contrast: 0.2}
  plywood: {type: wood, color: [0.55, 0.40, 0.25], color2: [0.35, 0.22, 0.12], scale: 0.15, contrast: 0.5}
  bin: {type: metal, color: [0.20, 0.30, 0.55], scale: 0.2, contrast: 0.2, roughness: 0.4}
  steel: {type: metal, color: [0.30, 0.30, 0.32], scale: 0.1, contrast: 0.2, roughness: 0.3}
floor: {material: carpet}
walls:
  - {from: [0, 0], to: [3, 0], height: 0.6, thickness: 0.04, material: panel}
  - {from: [3, 0], to: [3, 4], height: 0.6, thickness: 0.04, material: panel}
  - {from: [3, 4], to: [0, 4], height: 0.6, thickness: 0.04, material: plywood}
  - {from: [0, 4], to: [0, 0], height: 0.6, thickness: 0.04, material: panel}
  - {from: [-1.5, -1.5], to: [4.5, -1.5], height: 2.6, thickness: 0.12, material: room_wall}
  - {from: [4.5, -1.5], to: [4.5, 5.5], height: 2.6, thickness: 0.12, material: room_wall}
  - {from: [4.5, 5.5], to: [-1.5, 5.5], height: 2.6, thickness: 0.12, material: room_wall}
  - {from: [-1.5, 5.5], to: [-1.5, -1.5], height: 2.6, thickness: 0.12, material: room_wall}
boxes:
  - {center: [2.2, 1], size: [0.5, 0.4], height: 0.4, yaw_deg: 20, material: plywood}
  - {center: [0.8, 2.9], size: [0.45, 0.45], height: 0.3, yaw_deg: -10, material: crate_carpet}
cylinders:
  - {center: [2.3, 3.1], radius: 0.15, height: 0.5, material: bin}
  - {center: [1, 1.6], radius: 0.015, height: 0.35, material: steel}
lights:
  ambient: 0.3
  points:
    - {position: [1.5, 1.2, 2.5], intensity: 2.5, radius: 0.25}
    - {position: [1.5, 2.8, 2.5], intensity: 2.5, radius: 0.25}
ceiling: {height: 2.6}
start: {pose: [0.6, 0.6, 45]}
waypoints: [[0.6, 0.6], [2.4, 2.0], [1.7, 3.5], [0.45, 2.0]]
