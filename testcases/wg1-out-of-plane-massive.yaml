id: wg1-out-of-plane-massive
description: "Working Group case 1 on the massive tether: the TSS-1-like system with 146 kg of tether in 16 node beads, released 30 deg out of plane, at rest in the orbital frame, at zero tension"
# The Working Group's first standard case (1987) with the tether's mass: the
# same release as wg1-out-of-plane (30 deg out of plane, at rest in the
# orbital frame, every piece at its unstretched length: zero tension at
# t = 0), with the tether as 16 node beads. Besides the out-of-plane
# libration, its coupling into in-plane libration and the bobbing from zero
# tension, the massive chain shows the lateral (string) modes that the
# bobbing's varying tension pumps: bows of 28 m in plane and 53 m out of
# plane within the orbit, from a straight start.
# The pumping makes the case sensitive to its initial state: a 1e-6 m
# in-plane bow added at t = 0 has grown to 1.8e-3 m at the end of the orbit
# (docs/working-group-cases.md). Rounding is amplified the same way, so a
# simulator on inertial axes (6.7e6 m coordinates) stays 1.7e-8 from the
# reference in theta at any tolerance, and the tolerances allow for it.
# System and orbit from the data base (testcases/database.yaml,
# `tetherbench database tss1`): orbiter 1.0e+5 kg below, subsatellite 500 kg
# above, 20 km tether 2.54 mm in diameter with EA = 6.0e+4 N and 146 kg,
# undamped; 300 km circular orbit at 28.5 deg with J2. The reference
# (reference/wg1-out-of-plane-massive) is of this 16-bead model; its checks
# apply to a record of the same model.
system: tss1
tether_overrides: {beads: 16}
orbit: tss1-orbit
initial:
  out_of_plane_deg: 30
  unstretched: true     # every piece at its unstretched length: zero tension at t = 0
run:
  orbits: 1
  dt_out: 5
  integrator: auto
  rtol: 1.0e-13   # 0.9 CPU s; the reference's run
checks:
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 5.3e-8
    reason: "the reference (this suite, bdf, rtol 1.0e-13, 16 node beads) has an error estimate of 4.4e-11 (against rtol 1.0e-12); correct integrations of the same model with offsets from the CM reach 5.4e-11 (independent DOP853 peer), 6.1e-11 (dirk, rtol 1.0e-11) and 6.6e-11 (erk), on inertial axes 1.7e-8 whatever the tolerance (the peer at rtol 1e-12 and 1e-13, and at 1e-13 with atol 1e-9 m: the case amplifies the rounding of 6.7e6 m coordinates): allowance 3 x 1.75e-8"
    control: {kind: amplitude, size: 2.0e-7}
  - name: phi_history
    measure: max-deviation
    column: line.phi
    expected: reference
    tolerance: 1.6e-8
    reason: "error estimate 2.7e-11; relative peer 1.6e-11, dirk 1.8e-11, erk 1.8e-11; inertial peer 3.8e-9 to 5.1e-9: allowance 3 x 5.1e-9"
    control: {kind: amplitude, size: 6.0e-8}
  - name: bow_in_history
    measure: max-deviation
    column: line.bow_in
    expected: reference
    tolerance: 8.4e-5
    reason: "the largest distance of a bead from the end-to-end line in the orbit plane (28.1 m at most): error estimate 7.8e-8; relative peer 7.9e-8, dirk 1.1e-7, erk 9.9e-8; inertial peer 1.9e-5 to 2.8e-5 (the pumped string modes amplify its rounding): allowance 3 x 2.77e-5"
    control: {kind: amplitude, size: 3.0e-4}
  - name: bow_out_history
    measure: max-deviation
    column: line.bow_out
    expected: reference
    tolerance: 9.9e-5
    reason: "out of the plane (53.2 m at most): error estimate 9.2e-8; relative peer 9.6e-8, dirk 1.3e-7, erk 1.2e-7; inertial peer 2.4e-5 to 3.3e-5: allowance 3 x 3.26e-5"
    control: {kind: amplitude, size: 4.0e-4}
  - name: tension_history
    measure: max-deviation
    column: tether.s17.tension
    expected: reference
    tolerance: 6.2e-5
    reason: "the top piece's tension (75.0 N at most): error estimate 7.5e-7; relative peer 1.2e-7, erk 1.3e-7, dirk 3.4e-6 (the chain's highest modes, which no tolerance resolves in phase); inertial peer 1.5e-5 to 2.0e-5: allowance 3 x 2.02e-5"
    control: {kind: amplitude, size: 2.5e-4}
  - name: tension_peak
    measure: peak
    column: tether.s17.tension
    expected: reference
    tolerance: 2.5e-7
    reason: "the largest tension of the top piece (75.020 N; local maxima refined between rows) against the reference's: error estimate 1.4e-8; relative peer 1.4e-9, erk 2.1e-10, inertial peer 3.3e-9 to 3.9e-8, dirk 7.8e-8: allowance 3 x 7.8e-8"
    control: {kind: amplitude, size: 1.0e-6}
  - name: subsatellite_x_history
    measure: max-deviation
    column: subsatellite.x
    expected: reference
    tolerance: 7.5e-8
    reason: "the subsatellite's radial offset from the CM, over its largest value: error estimate 6.8e-11; relative peer 7.3e-11, dirk 9.4e-11, erk 9.0e-11; inertial peer 1.8e-8 to 2.5e-8: allowance 3 x 2.49e-8"
    control: {kind: amplitude, size: 3.0e-7}
  - name: subsatellite_y_history
    measure: max-deviation
    column: subsatellite.y
    expected: reference
    tolerance: 4.4e-8
    reason: "along-track offset: error estimate 3.7e-11; relative peer 4.2e-11, dirk 6.1e-11, erk 5.2e-11; inertial peer 1.0e-8 to 1.5e-8: allowance 3 x 1.46e-8"
    control: {kind: amplitude, size: 2.0e-7}
  - name: subsatellite_z_history
    measure: max-deviation
    column: subsatellite.z
    expected: reference
    tolerance: 7.0e-8
    reason: "out-of-plane offset: error estimate 7.2e-11; relative peer 6.8e-11, dirk 8.9e-11, erk 8.3e-11; inertial peer 1.7e-8 to 2.3e-8: allowance 3 x 2.32e-8"
    control: {kind: amplitude, size: 3.0e-7}
