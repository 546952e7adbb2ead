# A block on the straight segment of the shortest (short-short) path from A to B; a longer
# variant clears it.
vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  min_altitude: 20
  buildings:
    - {name: block, center: [360, 183], side: 50, height: 500}
waypoints:
  - {name: A, position: [0, 0, 100], heading: 180}
  - {name: B, position: [800, 200, 400], heading: 270, pitch: 10}
