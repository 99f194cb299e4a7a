id: libration-out-1km
description: out-of-plane libration, 1 km elastic tether, 1e5 kg and 500 kg, 300 km circular orbit
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
initial:
  out_of_plane_deg: 0.01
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
    tolerance: 1.0e-7
    reason: "the solution neglects O((L/R)^2) = 2.2e-8 (measured coefficient about 1.3) and O(amplitude^2) = 8e-9"
    control: {kind: frequency, size: 3.0e-7}
  - name: omega_linearised
    measure: frequency
    column: line.phi
    expected: bead-model:elastic-dumbbell.omega_out
    amplitude_correction: out-of-plane
    tolerance: 1.0e-8
    reason: "the linearised model's out-of-plane mode (exact at zero amplitude, finite length and stretch included) lowered by 9 A^2/52 = 5.3e-9 for the 0.01 deg amplitude (the roll pendulum's A^2/4 less the in-plane pitch it drives: docs/analytic/libration-coupling.md); measured 6.6e-13 (this suite; 3.2e-11 with the out-of-plane tolerance floored as in plane), 3.9e-12 (adams), 4.5e-13 (erk), 3.8e-13 (dirk), 1.4e-13 (independent DOP853 peer, offsets from the CM) and 7.9e-11 (the peer in inertial axes)"
    control: {kind: frequency, size: 3.0e-8}
