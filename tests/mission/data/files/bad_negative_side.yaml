vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  buildings:
    - {name: shed, center: [400, 300], side: -6, height: 5}
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
  - {name: W2, position: [600, 400, 300], heading: 0}
