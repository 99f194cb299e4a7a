# 1e5 is a number for YAML 1.2 but text for YAML 1.1 (PyYAML), line 7.
id: yaml11-number
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: orbiter, mass: 1e5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
run:
  t_end: 100
  dt_out: 10
