# An unclosed flow mapping on line 6.
id: bad-syntax
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: orbiter, mass: 1.0e+5
  - {name: subsatellite, mass: 500}
