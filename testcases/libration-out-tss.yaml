id: libration-out-tss
description: out-of-plane libration of a TSS-1-like system, 20 km tether, 300 km circular orbit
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
  out_of_plane_deg: 0.05
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  rtol: 1.0e-10
checks:
  - name: omega_out
    measure: frequency
    column: line.phi
    expected: elastic-dumbbell.omega_out
    tolerance: 3.0e-5
    reason: "the first-order finite-length correction is 3e-3 here; O((L/R)^2) = 9e-6 is neglected"
    control: {kind: frequency, size: 9.0e-5}
  - name: omega_linearised
    measure: frequency
    column: line.phi
    expected: bead-model:elastic-dumbbell.omega_out
    amplitude_correction: out-of-plane
    tolerance: 3.0e-9
    reason: "the linearised model's out-of-plane mode lowered by 9 A^2/52 = 1.3e-7 for the 0.05 deg amplitude (docs/analytic/libration-coupling.md); every simulator measures 8.5e-10 to 1.3e-9 (this suite 8.9e-10, adams 1.3e-9, erk and dirk 8.7e-10, the DOP853 peer 8.5e-10 and 8.7e-10): the elastic tether's coefficient is 0.7 % below the rigid dumbbell's 9/52 (0.1719 measured at 1 deg)"
    control: {kind: frequency, size: 1.0e-8}
