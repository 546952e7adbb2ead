vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  safety_margin: 1e308
  buildings: [{name: a, center: [1e6, 0], side: 1.7e308, height: 10}]
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 0}
  - {name: W2, position: [500, 0, 100], heading: 0}
