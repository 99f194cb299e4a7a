# A valid case for the CLI's unit tests: the 1 km dumbbell of libration-in-1km.
id: unit-dumbbell
description: 1 km elastic dumbbell, 1e5 kg and 500 kg, 300 km circular orbit
orbit:
  altitude: 300e3
  inclination_deg: 28.5
bodies:
  - {name: orbiter, mass: 1e5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2e4}
initial:
  in_plane_deg: 0.01
run:
  orbits: 3
  dt_out: 20
  integrator: bdf
  rtol: 1e-12
checks:
  - name: omega_libration
    measure: frequency
    column: line.theta
    expected: elastic-dumbbell.omega_libration
    tolerance: 1e-7
    reason: "the solution neglects O((L/R)^2) = 2.2e-8 and O(amplitude^2) = 8e-9"
