# Mission (a): free space. Six waypoints spread over a 1 km cube, as in the paper's first mission:
# every waypoint points away from the next one, so each segment turns hard at both ends, and the
# pitch of the waypoints ranges from -15 to +20 degrees. Nothing is in the way: every segment is
# the shortest CSC variant, and the variable-radius path is shorter than the fixed-radius one on
# every segment. Lengths in metres, angles in degrees.
vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 180, pitch: 0}
  - {name: W2, position: [800, 200, 400], heading: 270, pitch: 10}
  - {name: W3, position: [900, 900, 800], heading: 0, pitch: 0}
  - {name: W4, position: [200, 800, 500], heading: 90, pitch: -10}
  - {name: W5, position: [100, 200, 900], heading: 180, pitch: 20}
  - {name: W6, position: [900, 100, 200], heading: 90, pitch: -15}
