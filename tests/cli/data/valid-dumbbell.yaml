# A valid case for the CLI's unit tests: the 1 km dumbbell of libration-in-1km.
id: unit-dumbbell
description: 1 km elastic dumbbell, 1.0e+5 kg and 500 kg, 300 km circular orbit
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
initial:
  in_plane_deg: 0.01
run:
  orbits: 3
  dt_out: 20
  integrator: bdf
  rtol: 1.0e-12
checks:
  - name: omega_libration
    measure: frequency
    column: line.theta
    expected: elastic-dumbbell.omega_libration
    tolerance: 1.0e-7
    reason: "the solution neglects O((L/R)^2) = 2.2e-8 and O(amplitude^2) = 8.0e-9"
