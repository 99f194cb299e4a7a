# A mass that is not a number, line 7.
id: bad-mass
orbit:
  altitude: 300e3
bodies:
  - {name: orbiter, mass: 1e5}
  - {name: subsatellite, mass: heavy}
tether:
  - {name: tether, length: 1000, EA: 2e4}
run:
  orbits: 3
  dt_out: 20
