id: wg2-bowed-tether-continuum
description: "Working Group case 2 against the continuum: wg2-bowed-tether's first 600 s, checked against the continuous tether's histories (any model)"
# wg2-bowed-tether's situation (the Working Group's second standard case:
# both end masses on the local vertical, the massive tether bowed in plane
# and out of plane), over its first 600 s, with a reference of the
# continuous tether instead of one bead model: the 256-bead run, each
# column's error bar its Richardson estimate from 32, 64, 128 and 256 beads
# (reference/README.md, 'Continuum references'). Its checks apply to a
# record of any model (beads, finite elements, a continuum solver): each
# tolerance admits a model resolved as finely as 64 node beads, and the
# 32-bead model fails them. Over 600 s the histories are in the bead
# model's asymptotic range (orders 1.85 to 2.02 in theta, phi and the
# subsatellite's position); over the whole orbit the string modes' phases
# drift apart and the orders fall to 1.6 (docs/working-group-cases.md).
system: tss1
tether_overrides: {beads: 64}   # the suite's own run: the coarsest model the checks admit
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
  t_end: 600
  dt_out: 5
  integrator: auto
  rtol: 1.0e-10
reference: {model: continuum, beads: [32, 64, 128, 256]}
checks:
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 2.9e-04
    reason: "the line's in-plane angle against the continuous tether: the reference (256 node beads, bdf, rtol 1e-10) has an error estimate of 1.25e-05 (Richardson over 32..256 beads, and rtol); the tolerance admits a model resolved as finely as 64 node beads: the estimate + 1.5 x the 64-bead model's 1.79e-04 (bdf, dirk, adams and rows every 2.5 s alike to 1e-10 of it); the 32-bead model departs by 7.57e-04 and fails"
    control: {kind: amplitude, size: 9.0e-04}
  - name: phi_history
    measure: max-deviation
    column: line.phi
    expected: reference
    tolerance: 5.2e-04
    reason: "the line's out-of-plane angle against the continuous tether: the reference (256 node beads, bdf, rtol 1e-10) has an error estimate of 2.62e-05 (Richardson over 32..256 beads, and rtol); the tolerance admits a model resolved as finely as 64 node beads: the estimate + 1.5 x the 64-bead model's 3.27e-04 (bdf, dirk, adams and rows every 2.5 s alike to 1e-10 of it); the 32-bead model departs by 1.28e-03 and fails"
    control: {kind: amplitude, size: 1.6e-03}
  - name: bow_in_history
    measure: max-deviation
    column: line.bow_in
    expected: reference
    tolerance: 5.8e-03
    reason: "the largest in-plane deflection from the line against the continuous tether: the reference (256 node beads, bdf, rtol 1e-10) has an error estimate of 4.35e-04 (Richardson over 32..256 beads, and rtol); the tolerance admits a model resolved as finely as 64 node beads: the estimate + 1.5 x the 64-bead model's 3.58e-03 (bdf, dirk, adams and rows every 2.5 s alike to 1e-10 of it); the 32-bead model departs by 1.01e-02 and fails"
    control: {kind: amplitude, size: 1.8e-02}
  - name: bow_out_history
    measure: max-deviation
    column: line.bow_out
    expected: reference
    tolerance: 1.1e-02
    reason: "the largest out-of-plane deflection from the line against the continuous tether: the reference (256 node beads, bdf, rtol 1e-10) has an error estimate of 6.03e-04 (Richardson over 32..256 beads, and rtol); the tolerance admits a model resolved as finely as 64 node beads: the estimate + 1.5 x the 64-bead model's 6.95e-03 (bdf, dirk, adams and rows every 2.5 s alike to 1e-10 of it); the 32-bead model departs by 1.82e-02 and fails"
    control: {kind: amplitude, size: 3.3e-02}
  - name: subsatellite_x_history
    measure: max-deviation
    column: subsatellite.x
    expected: reference
    tolerance: 2.4e-08
    reason: "the subsatellite's radial position against the continuous tether: the reference (256 node beads, bdf, rtol 1e-10) has an error estimate of 1.09e-09 (Richardson over 32..256 beads, and rtol); the tolerance admits a model resolved as finely as 64 node beads: the estimate + 1.5 x the 64-bead model's 1.54e-08 (bdf, dirk, adams and rows every 2.5 s alike to 1e-10 of it); the 32-bead model departs by 6.25e-08 and fails"
    control: {kind: amplitude, size: 7.2e-08}
  - name: subsatellite_z_history
    measure: max-deviation
    column: subsatellite.z
    expected: reference
    tolerance: 5.2e-04
    reason: "the subsatellite's out-of-plane position against the continuous tether: the reference (256 node beads, bdf, rtol 1e-10) has an error estimate of 2.62e-05 (Richardson over 32..256 beads, and rtol); the tolerance admits a model resolved as finely as 64 node beads: the estimate + 1.5 x the 64-bead model's 3.27e-04 (bdf, dirk, adams and rows every 2.5 s alike to 1e-10 of it); the 32-bead model departs by 1.28e-03 and fails"
    control: {kind: amplitude, size: 1.6e-03}
