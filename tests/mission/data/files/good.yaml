# A good mission with every feature: comments, flow and block style, both kinds of direction.
vehicle: {airspeed: 18, load_factor: 1.5}
world:
  bounds: {min: [-500, -500, 0], max: [1500, 1500, 1200]}
  min_altitude: 20
  safety_margin: 5
  buildings:
    - {name: tower-a, center: [400, 300], side: 60, height: 500}
  cylinders:
    - name: mast
      center: [900, 200]
      radius: 10
      height: 300
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90, pitch: 0}
  - {name: W2, position: [600, 400, 300], direction: [1, 0, 0.2]}
  - {name: W3, position: [1000, 1000, 200], heading: -45}
planner: {note: other tools may add top-level sections}
