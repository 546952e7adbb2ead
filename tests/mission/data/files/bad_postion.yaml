vehicle: {airspeed: 15, load_factor: 1.2002}
waypoints:
  - name: W1
    position: [0, 0, 100]
    heading: 90
  - name: W2
    postion: [600, 400, 300]
    heading: 0
