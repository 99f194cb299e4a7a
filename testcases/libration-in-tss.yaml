id: libration-in-tss
description: in-plane libration of a TSS-1-like system, 20 km tether, 300 km circular orbit
# Orbiter 1.0e+5 kg below, subsatellite 500 kg above; tether 2.54 mm in diameter
# (5.07e-6 m^2) with an effective modulus of about 1.2e+10 Pa: EA = 6.0e+4 N.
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
  - {name: tether, length: 20.0e+3, EA: 6.0e+4}
initial:
  in_plane_deg: 0.05
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  rtol: 1.0e-10
checks:
  - name: omega_libration
    measure: frequency
    column: line.theta
    expected: elastic-dumbbell.omega_libration
    tolerance: 3.0e-5
    reason: "the first-order finite-length correction is 3e-3 here; O((L/R)^2) = 9e-6 is neglected"
    control: {kind: frequency, size: 9.0e-5}
  - name: omega_linearised
    measure: frequency
    column: line.theta
    expected: bead-model:elastic-dumbbell.omega_libration
    amplitude_correction: pendulum
    tolerance: 3.0e-9
    reason: "the linearised model's mode lowered by A^2/4 = 1.9e-7 for the 0.05 deg amplitude; left: 7.6e-10, the elastic part of the amplitude dependence (4e-3 of A^2/4, about 17/K), the same for every simulator: this suite 7.6e-10, erk 7.6e-10, dirk 7.5e-10, the DOP853 peer 7.6e-10 (offsets from the CM and inertial axes)"
    control: {kind: frequency, size: 9.0e-9}
