# A mission placed on the Earth (docs/autopilot.md): the origin in WGS84, the buildings'
# footprints from a GeoJSON file (city.geojson, a made-up district of seven blocks: a hall, a
# tower, an L-shaped station, a long thin arcade, a U-shaped court, a library and a clinic), and
# the waypoints by latitude, longitude and height above the ellipsoid. Plans in the east-north-up
# frame at the origin; 'csc3d plan --qgc' writes it for QGroundControl.
vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}
origin: {lat: 47.3769, lon: 8.5417, alt: 408.0, altitude: ellipsoid}
world:
  bounds: {min: [-300, -300, 0], max: [1400, 1400, 500]}
  min_altitude: 20
  safety_margin: 5
  footprints:
    - {file: city.geojson, coordinates: wgs84, height_property: height, tolerance: 3}
waypoints:
  - {name: W1, geo: [47.376900000, 8.541700000, 458.000], heading: 0}
  - {name: W2, geo: [47.380946326, 8.556265798, 478.111], heading: 90}
  - {name: W3, geo: [47.386792969, 8.549645834, 498.123], heading: 180}
  - {name: W4, geo: [47.383195743, 8.541700000, 458.038], heading: 270}
