vehicle: {airspeed: 15, load_factor: 1.2002}
waypoints:
  - {name: A, position: [0, 0, 100], heading: 0}
  - {name: B, position: [0, 0, 100], heading: 0}
