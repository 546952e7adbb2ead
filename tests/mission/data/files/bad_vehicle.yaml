vehicle:
  airspeed: 15
  load_factor: 0.9
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
  - {name: W2, position: [600, 400, 300], heading: 0}
