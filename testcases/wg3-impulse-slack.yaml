id: wg3-impulse-slack
description: "Working Group case 3 with slack phases: 2 m/s to the subsatellite of the TSS-1-like dumbbell along the tether toward the orbiter, from its hanging equilibrium; the tether goes slack and taut again twice every 97 s"
# The wg3 situation (wg3-massless: the massless tether of the data base's
# tss1 on its orbit tss1-orbit, the hanging equilibrium on the local
# vertical) with an impulse along the tether instead: 2 m/s to the
# subsatellite, radially down, toward the orbiter. Why 2 m/s: the static
# stretch is 13.317 m and the bobbing 0.077653 rad/s
# (`tetherbench database tss1`), so 1.034 m/s just reaches zero tension;
# twice that takes the tether slack at 1.71 m/s, crossing zero tension
# cleanly (the tension falls at EA v/L = 5.1 N/s), and the gravity gradient
# (3 n^2 L = 0.080 m/s^2) pulls it taut again 43 s later: 56 slack phases in
# the orbit, each 42.6 s, 97.1 s apart, with no damping to end them. The
# radial motion drives the in-plane libration through the Coriolis force.
# The suite's simulator locates every slack/taut transition (CVODE's root
# finding on the segment's strain: 112 in the orbit, docs/simulator.md).
# Rows every 0.5 s: the slack-intervals rule's straight line through the
# two taut rows next to each crossing errs by 0.011 s at 0.5 s and 0.038 s
# at 1 s (against the crossings of a 0.01 s run), as h^1.8.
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
    reason: "zonal gravity and an undamped tension-only tether conserve E through the slack phases (the elastic energy EA (l - l0)^2/(2 l0) while taut, 0 while slack, and its force are continuous at l = l0); correct integrations reach 2.7e-10 (this suite, bdf rtol 1.0e-13), 1.2e-9 (bdf 1.0e-12), 3.0e-10 (adams 1.0e-12), 2.5e-10 (erk 1.0e-12), 4.7e-11 (dirk 1.0e-12) and 6.8e-9 (bdf 1.0e-11); a 1.0e-6 error of the relative velocities gives 1e-6"
    control: {kind: velocity-drift, size: 1.0e-6}
  - name: slack_intervals
    measure: slack-intervals
    column: tether.tension
    expected: reference
    tolerance: 0.035
    reason: "each of the 56 zero-tension intervals' start and end against the reference's, in s: error estimate 6.9e-5 s (bdf rtol 1.0e-13 against 1.0e-12; 5.8e-4 s at 1.0e-11, 4.2e-3 s at 1.0e-10); adams, erk and dirk at rtol 1.0e-12 and 1.0e-11 reach 1.4e-5 to 8.0e-5 s; records every 1 s 0.028 s and every 0.25 s 7.8e-3 s (the crossing rule's error, common to both at the reference's 0.5 s rows, is not at others): allowance 1.25 x 0.028 s"
    control: {kind: frequency, size: 1.0e-5}
