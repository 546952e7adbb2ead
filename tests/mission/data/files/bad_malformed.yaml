vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  buildings:
    - {name: tower-a, center: [400, 300], side: 60, height: 500
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
