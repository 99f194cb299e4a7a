# The orbit's altitude misspelt on line 4.
id: bad-typo
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitudee: 300.0e+3
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
run:
  orbits: 3
  dt_out: 20
