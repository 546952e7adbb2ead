# Waypoints much closer than 4 rv (458 m), one a U-turn: planned and flagged.
vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  min_altitude: 20
  buildings:
    - {name: shed, center: [-150, 250], side: 30, height: 60}
waypoints:
  - {name: A, position: [0, 0, 150], heading: 0}
  - {name: B, position: [-60, 120, 170], heading: 180}
  - {name: C, position: [150, 200, 160], heading: 0, pitch: 10}
