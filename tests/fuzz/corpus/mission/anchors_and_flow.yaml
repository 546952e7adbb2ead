extra: &v {airspeed: 15, load_factor: 1.2002}
vehicle: *v
world:
  safety_margin: 1e308
  buildings: [{name: "a\tb", center: [1e300, -1e300], side: 1.7e308, height: .inf}]
waypoints: [{name: W1, position: [0, 0, 10], direction: [1e-300, 0, 0]}, {name: W2, position: [1, 2, 3], heading: 1e308, pitch: -90}]
