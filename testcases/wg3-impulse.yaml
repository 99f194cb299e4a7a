id: wg3-impulse
description: "Working Group case 3: an impulse of 0.5 m/s up, 1 m/s along-track and 0.5 m/s out of plane to the subsatellite of the TSS-1-like massive tether, from its hanging equilibrium"
# The Working Group's third standard case (1987): an impulse to the
# subsatellite from the hanging equilibrium. It shows the response of the
# libration (in and out of plane), the longitudinal bobbing (the radial
# part, 0.5 m/s: about 6 m against the 14.6 m static stretch, so the tether
# stays taut) and the lateral waves travelling down the tether.
# The hanging equilibrium of a massive tether on the local vertical at rest
# is straight: every bead on the vertical, each piece stretched by the
# tension there (docs/cases.md, initial state, step 1). The impulse is added
# to the subsatellite's velocity at t = 0, on the orbital frame's axes.
# System and orbit from the data base (testcases/database.yaml): 1e5 kg and
# 500 kg, 20 km, EA 6.0e+4 N, 146 kg of tether in 16 node beads, undamped;
# 300 km circular at 28.5 deg with J2. The reference (reference/wg3-impulse)
# is of that 16-bead model; its checks apply to a record of the same model.
system: tss1
tether_overrides: {beads: 16}
orbit: tss1-orbit
initial:
  impulse: {body: subsatellite, dv: [0.5, 1.0, 0.5]}   # m/s: radial (up), along-track, orbit normal
run:
  orbits: 1
  dt_out: 5
  integrator: auto
  rtol: 1.0e-10
checks:
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 2.0e-9
    reason: "the reference (this suite, bdf, rtol 1.0e-10, 16 node beads) has an error estimate of 1.5e-10; correct integrations of the same model reach 2.0e-11 (dirk), 3.1e-11 (independent DOP853 peer, offsets from the CM) and 2.7e-10 (the peer in inertial axes): allowance 1.8e-9"
    control: {kind: amplitude, size: 1.0e-5}
  - name: phi_history
    measure: max-deviation
    column: line.phi
    expected: reference
    tolerance: 3.0e-9
    reason: "error estimate 1.3e-10; dirk 2.0e-11, peer 5.6e-11 (relative) and 8.0e-10 to 1.2e-9 (inertial, rtol 1e-11 to 1e-13: rounding of 6.7e6 m coordinates, not integration): allowance 2.9e-9"
    control: {kind: amplitude, size: 1.0e-5}
  - name: bow_in_history
    measure: max-deviation
    column: line.bow_in
    expected: reference
    tolerance: 1.5e-7
    reason: "error estimate 1.5e-8; dirk 2.4e-9, peer 5.3e-9 (relative) and 4.5e-8 (inertial): allowance 1.3e-7"
    control: {kind: amplitude, size: 1.0e-5}
  - name: bow_out_history
    measure: max-deviation
    column: line.bow_out
    expected: reference
    tolerance: 5.0e-7
    reason: "error estimate 1.5e-8; dirk 1.6e-9, peer 3.7e-9 (relative) and 1.2e-7 to 1.9e-7 (inertial, 5e-6 m of the bow at any rtol: rounding of 6.7e6 m coordinates): allowance 4.8e-7"
    control: {kind: amplitude, size: 1.0e-5}
  - name: tension_history
    measure: max-deviation
    column: tether.s17.tension
    expected: reference
    tolerance: 5.0e-4
    reason: "the top piece rings at the chain's highest modes after the impulse, which no tolerance resolves in phase: error estimate 3.5e-4 (rtol 1.0e-10 against 1.0e-9); dirk 3.7e-5, peer 1.3e-4 (relative and inertial, rtol 1e-12) and 2.0e-4 (inertial, rtol 1e-11): allowance 1.5e-4"
    control: {kind: amplitude, size: 2.0e-3}
  - name: subsatellite_x_history
    measure: max-deviation
    column: subsatellite.x
    expected: reference
    tolerance: 3.7e-10
    reason: "radial offset: error estimate 1.7e-10; correct simulators of the 16-bead model reach 6.4e-11 (inertial DOP853), 6.3e-11 (relative DOP853, erk) and 1.8e-11 (dirk): allowance 3 x 6.4e-11"
    control: {kind: amplitude, size: 2.0e-9}
  - name: subsatellite_y_history
    measure: max-deviation
    column: subsatellite.y
    expected: reference
    tolerance: 1.1e-9
    reason: "along-track offset: error estimate 2.4e-10; correct simulators reach 2.7e-10 (inertial DOP853), 8.2e-11 (relative DOP853, erk) and 3.6e-11 (dirk): allowance 3 x 2.7e-10"
    control: {kind: amplitude, size: 5.0e-9}
  - name: subsatellite_z_history
    measure: max-deviation
    column: subsatellite.z
    expected: reference
    tolerance: 2.7e-9
    reason: "out-of-plane offset: error estimate 2.4e-10; correct simulators reach 8.1e-10 (inertial DOP853), 6.4e-11 (relative DOP853, erk) and 2.3e-11 (dirk): allowance 3 x 8.1e-10"
    control: {kind: amplitude, size: 1.0e-8}
