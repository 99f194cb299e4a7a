# A body named cm (the record's own cm.* columns), line 7.
id: body-cm
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: cm, mass: 1.0e+5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
run:
  t_end: 100
  dt_out: 10
