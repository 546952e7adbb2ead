vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  safety_margin: 5
  buildings:
    - {name: tower-a, center: [400, 300], side: 60, height: 500}
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
  - {name: W2, position: [440, 300, 300], heading: 0}
