vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  bounds: {min: [-500, -500, 0], max: [1500, 1500, 1200]}
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
  - {name: far, position: [1600, 400, 300], heading: 0}
