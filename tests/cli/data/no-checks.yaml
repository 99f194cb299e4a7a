# A valid case without checks: `check` refuses it before simulating.
id: no-checks
orbit:
  altitude: 300e3
bodies:
  - {name: orbiter, mass: 1e5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2e4}
run:
  t_end: 100
  dt_out: 10
