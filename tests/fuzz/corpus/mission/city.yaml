# A small city: the mission of the schema in issue 4. Lengths in metres, angles in degrees.
vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}
world:
  bounds: {min: [-500, -500, 0], max: [1500, 1500, 1200]}
  min_altitude: 20
  safety_margin: 5
  buildings:
    - {name: tower-a, center: [400, 300], side: 60, height: 500}
    - {name: tower-b, center: [700, 900], side: 40, height: 350}
    - {name: hall, center: [1100, 500], side: 80, height: 60}
  cylinders:
    - {name: mast, center: [900, 200], radius: 10, height: 300}
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90, pitch: 0}
  - {name: W2, position: [600, 400, 300], direction: [1, 0, 0.2]}
  - {name: W3, position: [1200, 1200, 250], heading: 180, pitch: -5}
  - {name: W4, position: [100, 1000, 150], heading: 270}
