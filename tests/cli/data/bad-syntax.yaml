# An unclosed flow mapping on line 6.
id: bad-syntax
orbit:
  altitude: 300e3
bodies:
  - {name: orbiter, mass: 1e5
  - {name: subsatellite, mass: 500}
