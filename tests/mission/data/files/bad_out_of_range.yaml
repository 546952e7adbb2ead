vehicle: {airspeed: 15, load_factor: 1.2002}
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
  - {name: W2, position: [400000, 0, 100], heading: 0}
  - {name: W3, position: [800000, 100, 100], heading: 0}
  - {name: W4, position: [1310000, 100, 100], heading: 0}
