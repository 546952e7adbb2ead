# Mission (b): the waypoints of mission (a) among buildings. tower-1 stands on the straight
# segment of the shortest path from W1 to W2 (short-short) and tower-2 on that from W3 to W4;
# the planner takes the next variant in order of length that clears (for W1 -> W2, long-short
# dips below the minimum altitude, so short-long is taken). The other buildings are not in the
# way. Lengths in metres, angles in degrees.
vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}
world:
  min_altitude: 20
  safety_margin: 5
  buildings:
    - {name: tower-1, center: [360, 183], side: 60, height: 400}
    - {name: tower-2, center: [584, 779], side: 50, height: 650}
    - {name: hall, center: [500, 480], side: 80, height: 120}
    - {name: depot, center: [1000, 600], side: 40, height: 80}
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 180, pitch: 0}
  - {name: W2, position: [800, 200, 400], heading: 270, pitch: 10}
  - {name: W3, position: [900, 900, 800], heading: 0, pitch: 0}
  - {name: W4, position: [200, 800, 500], heading: 90, pitch: -10}
  - {name: W5, position: [100, 200, 900], heading: 180, pitch: 20}
  - {name: W6, position: [900, 100, 200], heading: 90, pitch: -15}
