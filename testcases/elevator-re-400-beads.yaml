id: elevator-re-400-beads
description: "space elevator: elevator-re-400 (the 10 m RE crawl, 1/alpha = 400 s) on massive Kevlar tethers, 2 node beads per segment; the beads stay at their material coordinates, the pieces next to the elevator crawl"
# elevator-re-400's system and crawl with the tethers' own mass: Kevlar 29,
# 1 mm, density 1440 kg/m^3, 1.1309733552923255e-3 kg/m (s1 11.31 kg, s2
# 1.131 kg, s3 10.18 kg), node-based beads (docs/cases.md, 'Bodies and
# tether'); 2 beads per segment here (`tetherbench converge` sets 1, 2, 4, 8).
# The beads stay at their material coordinates: the crawl changes only the
# piece of s2 next to the elevator (lengthened by dl(t - 1000 s)) and the
# piece of s3 next to it (shortened by as much). The 9.92 m crawl passes no
# bead: the pieces next to the elevator are 1000/(N + 1) m (s2) and
# 9000/(N + 1) m (s3), 111 m and 1000 m at N = 8. The command is
# elevator-re-400's (solved for the massless chain; the travel averaged
# after the crawl, 9.99094 m, is the massless chain's 9.9909 m within
# 0.1 mm). The convergence study in beads and what the massive chain
# converges to: docs/elevator-scenarios.md, 'Convergence in beads'.
orbit: elevator-orbit
bodies:   # lower end first
  - {name: lower, mass: 10496.6}      # kg: elevator-re-400's (the CM at the station, massless tethers)
  - {name: station, mass: 2.4e+5}     # kg, representative
  - {name: elevator, mass: 5000}      # kg, representative
  - {name: upper, mass: 1.0e+4}       # kg, representative
tether:   # lower end first; mass = 1440 kg/m^3 x pi (1 mm)^2/4 x length
  - {name: s1, length: 10.0e+3, EA: 54977.871437821379, mass: 11.309733552923255, beads: 2}
  - {name: s2, length: 1000, EA: 54977.871437821379, mass: 1.1309733552923256, beads: 2}
  - {name: s3, length: 9000, EA: 54977.871437821379, mass: 10.178760197630929, beads: 2}
crawl: {law: re, distance: 9.9232863110544312, alpha_inv: 400, gamma: 4, delay: 1000, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 12000
  dt_out: 5
  integrator: auto
  rtol: 1.0e-13   # as elevator-re-400 (the beads' own modes, periods of 0.2 to 30 s, ring undamped)
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: re-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's whole unstretched length (its piece next to the elevator crawls) against the RE law's closed form dl'(t - 1000 s): the same formula, deviation 0; 1e-9 allows another evaluation of the closed form; a law 1e-8 too large fails it"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 3.8e-06
    reason: "the station's radial specific force: the reference (2 beads per segment, bdf, rtol 1.0e-13) has an error estimate of 7.97e-07; correct simulators of the same model reach dirk 4.1e-07, erk 3.9e-07 (rtol 1e-12), dirk 5.1e-07, erk 3.9e-07 (1e-13), 7.9e-07 and 9.8e-07 (bdf, rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 9.8e-07; the massless chain (elevator-re-400) differs by 3.6e-04"
    control: {kind: amplitude, size: 1.1e-05}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 2.0e-07
    reason: "the elevator's specific force along s3's piece next to it: the reference (2 beads per segment, bdf, rtol 1.0e-13) has an error estimate of 4.44e-08; correct simulators of the same model reach dirk 2.1e-08, erk 2.2e-08 (rtol 1e-12), dirk 2.6e-08, erk 2.1e-08 (1e-13), 4.0e-08 and 5.2e-08 (bdf, rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 5.2e-08; the massless chain differs by 4.7e-06"
    control: {kind: amplitude, size: 6.0e-07}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 9.6e-09
    reason: "s2's tension at the elevator (its piece next to it): the reference (2 beads per segment, bdf, rtol 1.0e-13) has an error estimate of 2.15e-09; correct simulators of the same model reach dirk 1.0e-09, erk 9.9e-10 (rtol 1e-12), dirk 1.3e-09, erk 1.0e-09 (1e-13), 1.9e-09 and 2.5e-09 (bdf, rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 2.49e-09; the massless chain differs by 5.4e-04 (s3's tidal weight, 0.219 N)"
    control: {kind: amplitude, size: 2.9e-08}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 5.7e-10
    reason: "the line's in-plane angle: the reference (2 beads per segment, bdf, rtol 1.0e-13) has an error estimate of 1.24e-10; correct simulators of the same model reach dirk 1.5e-10, erk 1.0e-10 (rtol 1e-12), dirk 1.0e-10, erk 9.8e-11 (1e-13), 5.6e-11 and 5.2e-11 (bdf, rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 1.47e-10; the massless chain differs by 2.5e-05"
    control: {kind: amplitude, size: 1.7e-09}
  - name: crawl_end_time
    measure: crossing-time
    column: s2.l0
    level: 9.913363024743377   # (1 - tau) x the commanded 9.9232863110544312 m: the law's end as its duration defines it
    expected: 5317
    tolerance: 0.0019
    reason: "the time s2's controlled length (its pieces' summed) comes within tau = 1e-3 of its end (t_F: the law's duration + the 1000 s lag) against the report's 5317 s, within the issue's 10 s; linear interpolation between the 5 s rows errs by under 1e-3 s there; a clock or a law 15 s late fails it"
    control: {kind: frequency, size: 0.0028}
  - name: travel_after_crawl
    measure: mean-change
    column: s2.length
    window: {from: 5817.4, to: 11371.0}   # one orbital period from 500 s after the crawl's end
    expected: 10
    tolerance: 1.0e-2
    reason: "s2's length along its beads (the elevator-station distance when straight) changes by the 10 m the command travels in the static equilibrium, within the issue's 1 %, averaged over one orbital period after the crawl; a travel 1.5 % long fails it"
    control: {kind: amplitude, size: 1.5e-2}
