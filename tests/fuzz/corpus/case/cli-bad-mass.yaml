# A mass that is not a number, line 7.
id: bad-mass
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: subsatellite, mass: heavy}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
run:
  orbits: 3
  dt_out: 20
