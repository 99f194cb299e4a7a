id: libration-out-small
description: out-of-plane libration at 0.001 deg, 3 km elastic tether, 1e5 kg and 1e4 kg, 300 km circular orbit
# Offsets from the equilibrium of 5.2 cm (subsatellite) and 5.2 mm (orbiter)
# out of the plane: far below 64 ulps of the 3 km segment over rtol, the
# in-plane tolerance floor (docs/simulator.md, "Tolerances").
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: subsatellite, mass: 1.0e+4}
tether:
  - {name: tether, length: 3000, EA: 2.0e+4}
initial:
  out_of_plane_deg: 0.001
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: omega_out
    measure: frequency
    column: line.phi
    expected: elastic-dumbbell.omega_out
    tolerance: 5.0e-7
    reason: "the solution neglects O((L/R)^2) = 2.0e-7 (measured 1.66e-7); the amplitude's O(A^2) is 5e-11"
    control: {kind: frequency, size: 1.5e-6}
  - name: omega_linearised
    measure: frequency
    column: line.phi
    expected: bead-model:elastic-dumbbell.omega_out
    amplitude_correction: out-of-plane
    tolerance: 1.0e-8
    reason: "the linearised mode lowered by 9 A^2/52 = 5.3e-11 (0.001 deg); measured 5.6e-13 (bdf), 2.1e-12 (adams), 9.9e-13 (erk), 1.5e-12 (dirk), 7.0e-13 (DOP853 peer, offsets from the CM); inertial axes round 6.7e6 m coordinates on 5 mm offsets: 3.5e-10 at rtol 1e-12, 3.5e-9 at 1e-13, so 3 x that; the suite's 1e-11 on this case is asserted in tests/simulator/test_run.c"
    control: {kind: frequency, size: 3.0e-8}
