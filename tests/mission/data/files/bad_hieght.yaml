vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  buildings:
    - {name: tower-a, center: [400, 300], side: 60, height: 500}
    - {name: tower-b, center: [800, 300], side: 60, hieght: 500}
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
  - {name: W2, position: [600, 400, 300], heading: 0}
