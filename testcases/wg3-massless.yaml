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
  integrator: bdf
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
