id: wg2-bowed-tether
description: "Working Group case 2: the TSS-1-like massive tether on the local vertical, bowed in plane (10 m) and out of plane (5 m)"
# The Working Group's second standard case (1987): both end masses on the
# local vertical, the massive tether bowed in a combination of in-plane and
# out-of-plane shapes. It shows the tether's lateral (string) modes, their
# coupling, and their effect on the end masses (the line's libration and
# the subsatellite's motion).
# System and orbit from the data base (testcases/database.yaml,
# `tetherbench database tss1`): 1e5 kg and 500 kg, 20 km, EA 6.0e+4 N,
# 146 kg of tether, undamped; 300 km circular at 28.5 deg with J2. The
# suite's simulator models the tether as 16 node beads; the reference
# (reference/wg2-bowed-tether) is that model's, so its checks apply to a
# record of the same 16-bead model (others: n/a). Over one orbit the
# histories depend on the bead count far more than on the integration:
# 16 against 32 beads differ by 2.1e-3 (theta), 2.5e-3 (phi), 12 % (in-plane
# bow) and 47 % (out-of-plane bow), the string modes' phases drifting apart.
system: tss1
tether_overrides: {beads: 16}
orbit: tss1-orbit
initial:
  # From the stretched equilibrium on the vertical, at rest. Across the line
  # in the orbit plane: 10 m at the middle, a parabola zero at both ends,
  # 20/3 (P2 - P0) = 10 (1 - s^2); out of the plane: an S of 5 m peaks,
  # 3 sqrt(3) (P3 - P1) = 7.5 sqrt(3) (s^3 - s) (P1 and P3 cancel at the ends)
  # with extrema of -+5 m at s = -+1/sqrt(3). s = 2 x/L - 1 along the line.
  ring:
    - {direction: in-plane, legendre: [-6.6666666666666667, 0, 6.6666666666666667]}
    - {direction: out-of-plane, legendre: [0, -5.196152422706632, 0, 5.196152422706632]}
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
    reason: "the reference (this suite, bdf, rtol 1.0e-10, 16 node beads) has an error estimate of 6.4e-11; correct integrations of the same model reach 3.1e-11 (dirk), 2.4e-11 (independent DOP853 peer, offsets from the CM) and 5.2e-10 (the peer in inertial axes, rounding of 6.7e6 m coordinates): allowance 1.9e-9"
    control: {kind: amplitude, size: 1.0e-5}
  - name: phi_history
    measure: max-deviation
    column: line.phi
    expected: reference
    tolerance: 2.0e-9
    reason: "error estimate 3.7e-11; dirk 3.2e-11, peer 2.5e-11 (relative) and 2.5e-10 (inertial): allowance 1.9e-9"
    control: {kind: amplitude, size: 1.0e-5}
  - name: bow_in_history
    measure: max-deviation
    column: line.bow_in
    expected: reference
    tolerance: 1.5e-7
    reason: "error estimate 4.7e-8; dirk 4.5e-9, peer 3.5e-9 (relative) and 4.1e-9 (inertial): allowance 1.0e-7"
    control: {kind: amplitude, size: 1.0e-5}
  - name: bow_out_history
    measure: max-deviation
    column: line.bow_out
    expected: reference
    tolerance: 1.2e-7
    reason: "error estimate 1.4e-8; dirk 3.4e-8, peer 1.6e-8 (relative) and 1.7e-8 (inertial): allowance 1.0e-7"
    control: {kind: amplitude, size: 1.0e-5}
  - name: subsatellite_x_history
    measure: max-deviation
    column: subsatellite.x
    expected: reference
    tolerance: 1.3e-11
    reason: "radial offset (19.9 km): error estimate 3.7e-13; correct simulators of the 16-bead model reach 3.3e-12 (inertial DOP853), 3.9e-13 (relative DOP853, erk) and 4.1e-12 (dirk): allowance 3 x 4.1e-12"
    control: {kind: amplitude, size: 1.0e-10}
  - name: subsatellite_y_history
    measure: max-deviation
    column: subsatellite.y
    expected: reference
    tolerance: 1.7e-9
    reason: "along-track offset: error estimate 6.4e-11; correct simulators reach 5.3e-10 (inertial DOP853), 2.4e-11 (relative DOP853), 2.0e-11 (erk) and 3.1e-11 (dirk): allowance 3 x 5.3e-10"
    control: {kind: amplitude, size: 1.0e-8}
  - name: subsatellite_z_history
    measure: max-deviation
    column: subsatellite.z
    expected: reference
    tolerance: 9.5e-10
    reason: "out-of-plane offset: error estimate 3.7e-11; correct simulators reach 3.0e-10 (inertial DOP853), 2.5e-11 (relative DOP853), 2.4e-11 (erk) and 3.2e-11 (dirk): allowance 3 x 3.0e-10"
    control: {kind: amplitude, size: 1.0e-8}
