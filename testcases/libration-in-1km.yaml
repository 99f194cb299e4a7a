id: libration-in-1km
description: in-plane libration, 1 km elastic tether, 1e5 kg and 500 kg, 300 km circular orbit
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
  in_plane_deg: 0.01
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: omega_libration
    measure: frequency
    column: line.theta
    expected: elastic-dumbbell.omega_libration
    tolerance: 1.0e-7
    reason: "the solution neglects O((L/R)^2) = 2.2e-8 (measured coefficient about 1.3) and O(amplitude^2) = 8e-9"
    control: {kind: frequency, size: 3.0e-7}
  - name: omega_linearised
    measure: frequency
    column: line.theta
    expected: bead-model:elastic-dumbbell.omega_libration
    amplitude_correction: pendulum
    tolerance: 1.0e-8
    reason: "the linearised model's mode (exact at zero amplitude, finite length and stretch included) lowered by A^2/4 = 7.6e-9 for the 0.01 deg amplitude; measured 1.4e-14 (this suite), 1.5e-12 (erk), 7.3e-11 (dirk), 1.5e-12 (independent DOP853 peer, offsets from the CM) and 2.5e-9 (the peer in inertial axes: rounding of 6.7e6 m coordinates)"
    control: {kind: frequency, size: 3.0e-8}
