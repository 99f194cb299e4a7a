# A Latin-1 byte (0xe9) in the description, line 3.
id: non-utf8
description: café
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
run:
  t_end: 100
  dt_out: 10
