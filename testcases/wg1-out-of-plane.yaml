id: wg1-out-of-plane
description: "Working Group case 1: a TSS-1-like system released 30 deg out of plane, at rest in the orbital frame, at zero tension"
# The Working Group's first standard case (1987): a large out-of-plane
# initial condition, at rest with zero tension. It shows out-of-plane
# libration (period T/2), its coupling into in-plane libration (the Coriolis
# force of the out-of-plane swing), and longitudinal bobbing (81 s) that
# starts from zero tension and returns to it near the extreme angles.
# The Working Group's system and orbit, from the data base
# (testcases/database.yaml, `tetherbench database tss1`): orbiter 1.0e+5 kg
# below, subsatellite 500 kg above, 20 km tether 2.54 mm in diameter with
# EA = 6.0e+4 N, undamped, massless here (no tether_overrides); 300 km
# circular orbit at 28.5 deg with J2.
system: tss1
orbit: tss1-orbit
initial:
  out_of_plane_deg: 30
  unstretched: true     # the tether at its unstretched length: zero tension at t = 0
run:
  orbits: 10
  dt_out: 5   # the tether bobs at 81 s: the energy balance integrates the tidal work over it
  integrator: auto
  rtol: 1.0e-13   # the 30 deg swing's energy error at rtol 1.0e-12 is 3.6e-8 of S
checks:
  - name: energy
    measure: energy-drift
    column: state
    expected: zero
    tolerance: 2.0e-8
    reason: "zonal gravity and an undamped elastic tether conserve E, slack or taut (docs/analytic/conservation.md); correct simulators reach 5.5e-9 (this suite, bdf rtol 1.0e-13), 4.8e-9 (inertial DOP853, rtol 1.0e-12) and 7.0e-11 (relative DOP853); a 1.0e-6 error of the relative velocities gives 1e-6"
    control: {kind: velocity-drift, size: 1.0e-6}
  - name: axial_momentum
    measure: axial-momentum-drift
    column: state
    expected: zero
    tolerance: 1.0e-8
    reason: "zonal gravity exerts no torque about the axis; correct simulators reach 1.4e-10 (this suite), 2.9e-10 (inertial DOP853) and 1.3e-10 (relative DOP853); a 1.0e-6 error of the relative velocities gives 1e-6"
    control: {kind: velocity-drift, size: 1.0e-6}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 1.7e-8
    reason: "the reference's error estimate is 6.1e-9 (reference/wg1-out-of-plane); correct simulators reach 3.0e-9 (inertial DOP853, rtol 1.0e-12) and 1.0e-9 (relative DOP853): allowance 1.0e-8; a frequency error of 1e-9 shifts the 20 libration cycles by 1.3e-7"
    control: {kind: amplitude, size: 1.0e-7}
  - name: phi_history
    measure: max-deviation
    column: line.phi
    expected: reference
    tolerance: 1.2e-8
    reason: "the reference's error estimate is 9.9e-10 (reference/wg1-out-of-plane); correct simulators reach 7.6e-10 (inertial DOP853, rtol 1.0e-12) and 3.4e-10 (relative DOP853): allowance 1.0e-8"
    control: {kind: amplitude, size: 1.0e-7}
  - name: tension_peak
    measure: peak
    column: tether.tension
    expected: reference
    tolerance: 1.2e-5
    reason: "the largest tension (78.54 N at 43398 s; every local maximum of the rows refined between rows) against the reference's: error estimate 7.7e-6 (bdf rtol 1.0e-13 against 1.0e-12); correct simulators reach 1.3e-6 (relative DOP853 rtol 1.0e-12, and erk), 6.1e-8 (inertial DOP853), 1.1e-7 (dirk), and records sampled every 1 or 2.5 s 2.0e-7 (the 5 s reference's interpolation): allowance 3 x 1.3e-6; the tension carries the length's error times L/stretch = 770"
    control: {kind: amplitude, size: 3.0e-5}
  - name: tension_peak_time
    measure: peak-time
    column: tether.tension
    expected: reference
    tolerance: 4.4e-8
    reason: "the time of that peak, relative: error estimate 5.5e-10; correct simulators reach 4.5e-9 (inertial DOP853), 8.3e-11 (relative DOP853), 6.2e-11 (erk) and 1.2e-10 (dirk); records sampled every 2.5 s and 1 s 1.4e-8 and 6.7e-9 (a flat maximum's time from the 5 s reference's interpolation): allowance 3 x 1.4e-8; the other peaks are at least 5e-5 lower, so a simulator within the height's tolerance finds this one"
    control: {kind: frequency, size: 2.0e-7}
  - name: subsatellite_x_history
    measure: max-deviation
    column: subsatellite.x
    expected: reference
    tolerance: 4.0e-8
    reason: "the subsatellite's radial offset from the CM, over its largest value: error estimate 1.5e-8; correct simulators reach 8.3e-9 (inertial DOP853), 2.6e-9 (relative DOP853, erk) and 4.4e-10 (dirk): allowance 3 x 8.3e-9"
    control: {kind: amplitude, size: 1.0e-7}
  - name: subsatellite_y_history
    measure: max-deviation
    column: subsatellite.y
    expected: reference
    tolerance: 4.0e-8
    reason: "along-track offset: error estimate 1.5e-8; correct simulators reach 8.4e-9 (inertial DOP853), 2.6e-9 (relative DOP853, erk) and 5.5e-10 (dirk): allowance 3 x 8.4e-9"
    control: {kind: amplitude, size: 1.0e-7}
  - name: subsatellite_z_history
    measure: max-deviation
    column: subsatellite.z
    expected: reference
    tolerance: 4.1e-8
    reason: "out-of-plane offset: error estimate 1.5e-8; correct simulators reach 8.5e-9 (inertial DOP853), 2.7e-9 (relative DOP853, erk) and 5.2e-10 (dirk): allowance 3 x 8.5e-9"
    control: {kind: amplitude, size: 1.0e-7}
