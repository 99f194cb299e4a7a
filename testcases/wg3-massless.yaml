id: wg3-massless
description: "Working Group case 3, massless tether: the impulse of wg3-impulse to the subsatellite of the TSS-1-like dumbbell, from its hanging equilibrium"
# The massless variant of wg3-impulse: the same system and orbit from the
# data base (testcases/database.yaml), the tether massless (no
# tether_overrides), the same impulse to the subsatellite (0.5 m/s up,
# 1 m/s along-track, 0.5 m/s out of plane) from the equilibrium on the
# vertical. With no beads the model is the case itself: any simulator of two
# point masses and a tension-only segment is compared with the reference.
system: tss1
orbit: tss1-orbit
initial:
  impulse: {body: subsatellite, dv: [0.5, 1.0, 0.5]}   # m/s: radial (up), along-track, orbit normal
run:
  orbits: 1
  dt_out: 5
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: energy
    measure: energy-drift
    column: state
    expected: zero
    tolerance: 1.0e-8
    reason: "zonal gravity and an undamped elastic tether conserve E; correct integrations reach 2.7e-10 (this suite, bdf rtol 1.0e-12), 3.3e-10 (dirk) and 1.7e-11 (erk); a 1.0e-6 error of the relative velocities gives 1e-6"
    control: {kind: velocity-drift, size: 1.0e-6}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 1.2e-8
    reason: "the reference (bdf, rtol 1.0e-12) has an error estimate of 2.1e-9; dirk and erk at rtol 1.0e-12 differ by 4.5e-10 and 5.3e-10: allowance 1.0e-8"
    control: {kind: amplitude, size: 1.0e-6}
  - name: phi_history
    measure: max-deviation
    column: line.phi
    expected: reference
    tolerance: 1.1e-9
    reason: "error estimate 8.5e-11; dirk and erk differ by 1.0e-11 and 1.9e-11: allowance 1.0e-9"
    control: {kind: amplitude, size: 1.0e-6}
  - name: tension_history
    measure: max-deviation
    column: tether.tension
    expected: reference
    tolerance: 2.5e-6
    reason: "error estimate 1.1e-6 (the 81 s bobbing, 67 periods); dirk and erk differ by 4.5e-8 and 1.8e-7: allowance 1.4e-6"
    control: {kind: amplitude, size: 1.0e-5}
  - name: tension_peak
    measure: peak
    column: tether.tension
    expected: reference
    tolerance: 3.1e-7
    reason: "the largest tension (60.49 N at 21.0 s, the first stretch after the impulse) against the reference's: error estimate 2.0e-12 (bdf rtol 1.0e-12 against 1.0e-11); correct simulators reach 5.9e-9 (inertial DOP853, rtol 1.0e-12), 8.8e-11 (relative DOP853), 3.2e-11 (erk) and 5.9e-11 (dirk), and records sampled every 2.5 s or 1 s 1.0e-7 (the 5 s reference's interpolation near the start): allowance 3 x 1.0e-7"
    control: {kind: amplitude, size: 1.0e-6}
  - name: tension_peak_time
    measure: peak-time
    column: tether.tension
    expected: reference
    tolerance: 6.3e-6
    reason: "its time, relative to 21.0 s: error estimate 1.5e-8; correct simulators reach 1.3e-7 (inertial DOP853), 1.5e-9 (relative DOP853), 1.6e-8 (erk) and 7.1e-10 (dirk), and records sampled every 2.5 s or 1 s 2.1e-6 (a flat maximum's time from the 5 s reference's interpolation): allowance 3 x 2.1e-6"
    control: {kind: frequency, size: 2.0e-5}
  - name: subsatellite_x_history
    measure: max-deviation
    column: subsatellite.x
    expected: reference
    tolerance: 3.5e-9
    reason: "radial offset: error estimate 1.1e-9; correct simulators reach 8.0e-10 (inertial DOP853), 1.8e-10 (relative DOP853, erk) and 4.6e-11 (dirk): allowance 3 x 8.0e-10"
    control: {kind: amplitude, size: 1.0e-8}
  - name: subsatellite_y_history
    measure: max-deviation
    column: subsatellite.y
    expected: reference
    tolerance: 7.4e-9
    reason: "along-track offset: error estimate 2.5e-9; correct simulators reach 1.6e-9 (inertial DOP853), 6.0e-10 (relative DOP853, erk) and 4.6e-10 (dirk): allowance 3 x 1.6e-9"
    control: {kind: amplitude, size: 2.0e-8}
  - name: subsatellite_z_history
    measure: max-deviation
    column: subsatellite.z
    expected: reference
    tolerance: 3.0e-9
    reason: "out-of-plane offset: error estimate 8.4e-10; correct simulators reach 7.1e-10 (inertial DOP853), 1.5e-10 (relative DOP853, erk) and 4.1e-11 (dirk): allowance 3 x 7.1e-10"
    control: {kind: amplitude, size: 1.0e-8}
