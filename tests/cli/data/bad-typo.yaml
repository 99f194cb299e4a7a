# The orbit's altitude misspelt on line 4.
id: bad-typo
orbit:
  altitudee: 300e3
bodies:
  - {name: orbiter, mass: 1e5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2e4}
run:
  orbits: 3
  dt_out: 20
