# B lies 20 m in front of a cliff (a cylinder 1 km in radius, 1 km tall) and points at it: no
# path can leave B, since the tightest turn (rh = 34.6 m) needs more room. A -> B and C -> D can
# be flown; B -> C cannot.
vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  bounds: {min: [-1000, -600, 0], max: [700, 1200, 600]}
  min_altitude: 20
  cylinders:
    - {name: cliff, center: [1620, 0], radius: 1000, height: 1000}
waypoints:
  - {name: A, position: [0, 0, 150], heading: 0}
  - {name: B, position: [600, 0, 150], heading: 0}
  - {name: C, position: [0, 600, 150], heading: 180}
  - {name: D, position: [-600, 600, 200], heading: 180}
