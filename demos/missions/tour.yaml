# Every fallback in one mission (the README's picture):
#   W1 -> W2  the shortest variant hits the hall; the next variant (short-long) clears
#   W2 -> W3  the shortest variant, nothing in the way
#   W3 -> W4  all four variants hit the kiosk or the depot; a wider turn clears
#   W4 -> W5  the tower blocks every variant and every wider turn; the planner goes round it
#   W5 -> W6  a pair closer than 4 rv (224 m apart): handled, and flagged
# Lengths in metres, angles in degrees.
vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}
world:
  bounds: {min: [-300, -800, 0], max: [1700, 1600, 600]}
  min_altitude: 20
  safety_margin: 5
  buildings:
    - {name: hall, center: [600, 180], side: 40, height: 400}
    - {name: kiosk, center: [865.4, 1165.4], side: 20, height: 300}
    - {name: depot, center: [865.4, 1234.6], side: 20, height: 300}
    - {name: tower, center: [1200, 100], side: 250, height: 600}
waypoints:
  - {name: W1, position: [0, 0, 120], heading: 0}
  - {name: W2, position: [900, 300, 200], heading: 90}
  - {name: W3, position: [900, 1200, 200], heading: 180}
  - {name: W4, position: [1200, 600, 200], heading: 270}
  - {name: W5, position: [1200, -400, 250], heading: 270}
  - {name: W6, position: [1000, -300, 250], heading: 90}
