# A wide drum between A and B reaching the top of the bounds: no variant and no wider turn gets
# past it; a planner must go round.
vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  bounds: {min: [-400, -700, 0], max: [1400, 700, 500]}
  min_altitude: 20
  cylinders:
    - {name: drum, center: [500, 0], radius: 180, height: 500}
waypoints:
  - {name: A, position: [0, 0, 150], heading: 0}
  - {name: B, position: [1000, 20, 180], heading: 0}
