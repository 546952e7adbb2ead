vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  min_altitude: 20
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
  - {name: low, position: [600, 400, 5], heading: 0}
