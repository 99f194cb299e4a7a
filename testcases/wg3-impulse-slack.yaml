id: wg3-impulse-slack
description: "Working Group case 3 with slack phases: 2 m/s to the subsatellite of the TSS-1-like dumbbell along the tether toward the orbiter, from its hanging equilibrium; the tether goes slack and taut again twice every 97 s"
# The wg3 situation (wg3-massless: the massless tether of the data base's
# tss1 on its orbit tss1-orbit, the hanging equilibrium on the local
# vertical) with an impulse along the tether instead: 2 m/s to the
# subsatellite, radially down, toward the orbiter. Why 2 m/s: the static
# stretch is 13.317 m and the bobbing 0.077653 rad/s
# (`tetherbench database tss1`), so 1.034 m/s just reaches zero tension;
# twice that takes the tether slack at about 1.7 m/s, crossing zero tension
# cleanly (the tension falls at EA v/L = 5.1 N/s), and the gravity gradient
# (3 n^2 L = 0.080 m/s^2) pulls it taut again 43 s later: 56 slack phases in
# the orbit, each 42.6 s, 97.1 s apart, with no damping to end them. The
# radial motion drives the in-plane libration through the Coriolis force.
# The suite's simulator locates every slack/taut transition (CVODE's root
# finding on the segment's strain: 112 in the orbit, docs/simulator.md).
# Rows every 0.5 s: the slack-intervals rule's straight line through the
# two taut rows next to each crossing errs by 0.011 s at 0.5 s and 0.038 s
# at 1 s (against the crossings of a 0.01 s run), as h^1.8. One orbit:
# 0.2 CPU s with the suite's simulator. The reference
# (reference/wg3-impulse-slack) holds t and tether.tension; the intervals
# it gives are in docs/working-group-cases.md.
system: tss1
orbit: tss1-orbit
initial:
  impulse: {body: subsatellite, dv: [-2.0, 0, 0]}   # m/s: radial (down: toward the orbiter, along the tether), along-track, orbit normal
run:
  orbits: 1
  dt_out: 0.5
  integrator: auto
  rtol: 1.0e-13
checks:
  - name: energy
    measure: energy-drift
    column: state
    expected: zero
    tolerance: 1.0e-8
    reason: "an undamped tension-only tether in zonal gravity conserves E through the slack phases (EA (l - l0)^2/(2 l0) while taut, 0 while slack: continuous, as its force is); reached: 2.7e-10 (bdf rtol 1.0e-13), 1.2e-9 (bdf 1.0e-12), 4.7e-11 to 3.0e-10 (adams, erk, dirk 1.0e-12), DOP853 peer 1.8e-9 (CM offsets, 1.0e-12) and 7.8e-10 (inertial, 1.0e-13; 6.4e-7 at 1.0e-12, stepping over the transitions); a 1.0e-6 error of the relative velocities gives 1e-6"
    control: {kind: velocity-drift, size: 1.0e-6}
  - name: slack_intervals
    measure: slack-intervals
    column: tether.tension
    expected: reference
    tolerance: 0.035
    reason: "the 56 zero-tension intervals' starts and ends against the reference's, s: error estimate 6.9e-5 (bdf rtol 1.0e-13 against 1.0e-12; 5.8e-4 at 1.0e-11); adams, erk, dirk at 1.0e-12 and 1.0e-11 1.4e-5 to 8.0e-5; DOP853 peer 1.9e-4 (CM offsets, 1.0e-12), 6.6e-5 (inertial, 1.0e-13); records every 1 s 0.028 and every 0.25 s 7.8e-3 (the crossing rule's error, common to both at the reference's 0.5 s rows, is not at others): allowance 1.25 x 0.028"
    control: {kind: frequency, size: 1.0e-5}
