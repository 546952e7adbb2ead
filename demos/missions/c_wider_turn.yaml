# Mission (c): only a wider turn clears. W1 flies east and must turn left, back to the north-west,
# towards W2; the kiosk stands on the tight left turn (radius rh = 34.6 m, the plane is level) and
# the depot on the tight right turn that the long variants start with. All four variants collide;
# widening both arcs to k r(psi) carries the left turn around the kiosk, and the smallest such k
# (about 1.55) is found by a scan and a bisection. W2 -> W3 is a plain shortest variant.
# Lengths in metres, angles in degrees.
vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}
world:
  min_altitude: 20
  buildings:
    - {name: kiosk, center: [34.6, 34.6], side: 20, height: 300}
    - {name: depot, center: [34.6, -34.6], side: 20, height: 300}
waypoints:
  - {name: W1, position: [0, 0, 150], heading: 0}
  - {name: W2, position: [-300, 600, 150], heading: 90}
  - {name: W3, position: [400, 1100, 250], heading: 0, pitch: 5}
