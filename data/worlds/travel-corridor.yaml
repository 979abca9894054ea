# travel-corridor: the travel-time experiment of Maier et al. (Table II, docs/selfsup-experiments.md):
# an initially empty 12 x 3 m corridor with a wooden floor; a crate and a cabinet stand against
# the walls near the start (what the first sweep learns obstacles from). `monoscan travel
# --obstacles N` adds 1-3 random boxes of their materials along the way. Not a built-in world.
name: travel-corridor
description: A 12 x 3 m corridor with a wooden floor, a crate and a cabinet near the start.
materials:
  wood_floor: {type: wood, color: [0.55, 0.42, 0.28], color2: [0.38, 0.27, 0.16], scale: 0.18, contrast: 0.35, roughness: 0.7}
  wall: {type: paint, color: [0.80, 0.79, 0.74], scale: 0.6, contrast: 0.2}
  crate: {type: wood, color: [0.62, 0.30, 0.20], color2: [0.42, 0.18, 0.10], scale: 0.1, contrast: 0.4}
  cabinet: {type: metal, color: [0.30, 0.42, 0.30], scale: 0.3, contrast: 0.2, roughness: 0.5}
floor: {material: wood_floor}
walls:
  - {from: [0, 0], to: [12, 0], height: 2.6, thickness: 0.12, material: wall}
  - {from: [12, 0], to: [12, 3], height: 2.6, thickness: 0.12, material: wall}
  - {from: [12, 3], to: [0, 3], height: 2.6, thickness: 0.12, material: wall}
  - {from: [0, 3], to: [0, 0], height: 2.6, thickness: 0.12, material: wall}
boxes:
  - {center: [2.4, 0.45], size: [0.5, 0.5], height: 0.5, yaw_deg: 10, material: crate}
  - {center: [3.0, 2.6], size: [0.6, 0.4], height: 0.6, yaw_deg: -5, material: cabinet}
lights:
  ambient: 0.22
  points:
    - {position: [2, 1.5, 2.5], intensity: 2.4, radius: 0.3}
    - {position: [5, 1.5, 2.5], intensity: 2.4, radius: 0.3}
    - {position: [8, 1.5, 2.5], intensity: 2.4, radius: 0.3}
    - {position: [11, 1.5, 2.5], intensity: 2.4, radius: 0.3}
ceiling: {height: 2.6, color: [0.85, 0.85, 0.82]}
start: {pose: [0.8, 1.5, 0]}
waypoints: [[0.8, 1.5], [11.2, 1.5]]
