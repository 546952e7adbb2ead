vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  cylinders:
    - name: mast
      center: [900, 200]
      radius: 10
waypoints:
  - {name: W1, position: [0, 0, 100], heading: 90}
  - {name: W2, position: [600, 400, 300], heading: 0}
