# A level pair: the tight left turn out of A (radius rh) runs into the post, the tight right
# turn the long variants begin with into the pillar; only a wider turn clears.
vehicle: {airspeed: 15, load_factor: 1.2002}
world:
  min_altitude: 20
  cylinders:
    - {name: post, center: [34.6, 34.6], radius: 12, height: 400}
    - {name: pillar, center: [34.6, -34.6], radius: 12, height: 400}
waypoints:
  - {name: A, position: [0, 0, 150], heading: 0}
  - {name: B, position: [-300, 600, 150], heading: 90}
