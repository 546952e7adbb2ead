# A denser grid of buildings with streets between them; the waypoints fly across it.
vehicle:
  airspeed: 15
  load_factor: 1.2002
world:
  bounds:
    min: [-800, -800, 0]
    max: [1800, 1800, 800]
  min_altitude: 30
  safety_margin: 3
  buildings:
    - {name: block-1-1, center: [0, 0], side: 50, height: 120}
    - {name: block-1-2, center: [0, 200], side: 50, height: 180}
    - {name: block-1-3, center: [0, 400], side: 50, height: 90}
    - {name: block-2-1, center: [200, 0], side: 50, height: 240}
    - {name: block-2-2, center: [200, 200], side: 50, height: 60}
    - {name: block-2-3, center: [200, 400], side: 50, height: 150}
    - {name: block-3-1, center: [400, 0], side: 50, height: 200}
    - {name: block-3-2, center: [400, 200], side: 50, height: 110}
    - {name: block-3-3, center: [400, 400], side: 50, height: 300}
  cylinders:
    - {name: antenna, center: [600, 600], radius: 4, height: 400}
waypoints:
  - name: start
    position: [-600, -600, 100]
    heading: 45
  - name: over-the-blocks
    position: [300, 300, 350]
    heading: 45
    pitch: 5
  - name: finish
    position: [1400, 1200, 200]
    direction: [0, 1, 0]
