# Mission (d): only the planner gets through. A tower 250 m wide stands between W1 and W2 and
# reaches the top of the bounds: every CSC variant and every wider turn runs into it (or below
# the minimum altitude), and the sampling planner in the CSC state space routes around it as a
# chain of CSC pieces. Lengths in metres, angles in degrees.
vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}
world:
  bounds: {min: [-400, -700, 0], max: [1400, 700, 600]}
  min_altitude: 20
  safety_margin: 5
  buildings:
    - {name: tower, center: [500, 0], side: 250, height: 600}
waypoints:
  - {name: W1, position: [0, 0, 150], heading: 0}
  - {name: W2, position: [1000, 0, 200], heading: 0}
