id: elevator-re-vs-mht
description: "space elevator, RE against MHT: a 10 m crawl, MHT law (reconstructed) 1/alpha = 400 s, gamma 4, 80 % at constant speed, after a 1000 s settling lag (t_F = 6135 s), four masses on massless Kevlar tethers with the seed report's longitudinal damper in series with every segment; its overshoot and ringing bounded below by RE's (elevator-re-400-series-dampers)"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md):
# lower platform, space station, elevator, upper platform on three massless
# tension-only tethers, each with the report's damper arrangement, the units
# of elevator-re-400-series-dampers: a unit (a spring kd beside a dashpot c)
# in series with the tether's elastic part (docs/analytic/longitudinal-damper.md,
# "The damper in series"), c z' = T - kd z, T = EA (l - l0 - z)/l0, kd =
# EA/l0 and the series rule's dashpot for the segment's two-body mode,
# c = 2^(3/4) kd/omega0 (`tetherbench analytic damper-dumbbell ...
# arrangement=series`: dashpot_tuned): s1 kd 5.4977871437821379 N/m,
# c 395.45355523833092 N s/m; s2 kd 54.977871437821379 N/m,
# c 872.71821059999843 N s/m; s3 kd 6.1086523819801532 N/m,
# c 239.98526408120756 N s/m. Lateral motion is left undamped, as in the
# report. Representative values, the report gives none: station 2.4e+5 kg;
# elevator 5000 kg, 1 km above the station; upper platform 1.0e+4 kg at the
# top of the 10 km upper tether (s2 + s3); lower tether s1 10 km; the lower
# platform's 10 496.6 kg as in elevator-re-400 (the CM lies 0.1285 m below
# the station with the units' static deformation). Tethers Kevlar 29, 1 mm,
# E = 70 GPa: EA = E pi d^2/4 = 54 977.87 N. The orbit: the data base's
# elevator-orbit (400 km circular, 28.5 deg, J2).
# The crawl: s2's unstretched length grows by dl(t - 1000 s) of the MHT law
# as the analytic library reconstructs it (1/alpha = 400 s, gamma = 4,
# chi = 0.2: 80 % of the distance at constant speed), s3's shrinks by as
# much, over 9.9194807616132774 m: the commanded crawl that moves the
# elevator 10 m from the station in the static stretched equilibrium with
# the units, the RE cases' (tb_system_crawl_distance_for, the static
# equilibria alone, asserted for this law in tests/simulator/test_damper.c,
# crawl_presolve_includes_the_units). The report's RE-vs-MHT run: its RE
# half (1/alpha = 400 s, gamma 4, Dt = 1000 s, the same lag and units) is
# elevator-re-400-series-dampers, whose start_kick and end_kick this case's
# lower bounds are stated against; the law's duration to within tau = 1e-3
# of the end is t_c = 5135 s, so t_F = 1000 s + t_c = 6135 s; the law ends,
# with its deceleration step, at 1000 s + 5179.77 s.
orbit: elevator-orbit
bodies:   # lower end first
  - {name: lower, mass: 10496.6}      # kg, as elevator-re-400
  - {name: station, mass: 2.4e+5}     # kg, representative
  - {name: elevator, mass: 5000}      # kg, representative
  - {name: upper, mass: 1.0e+4}       # kg, representative
tether:
  - {name: s1, length: 10.0e+3, EA: 54977.871437821379, damper: {stiffness: 5.4977871437821379, dashpot: 395.45355523833092, arrangement: series}}  # lower tether
  - {name: s2, length: 1000, EA: 54977.871437821379, damper: {stiffness: 54.977871437821379, dashpot: 872.71821059999843, arrangement: series}}     # station to elevator: lengthens
  - {name: s3, length: 9000, EA: 54977.871437821379, damper: {stiffness: 6.1086523819801532, dashpot: 239.98526408120756, arrangement: series}}      # elevator to upper platform: shortens
crawl: {law: mht, distance: 9.9194807616132774, alpha_inv: 400, gamma: 4, chi: 0.2, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 12000
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s undamped, 66.0 s with the units
  integrator: auto
  rtol: 1.0e-13   # as elevator-re-400-series-dampers
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: mht-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's unstretched length against the MHT law's closed form dl'(t - 1000 s): the same formula here, deviation 0 (written with 17 digits; the independent peer 2.2e-16); 1e-9 allows another evaluation of the closed form (rounding ~1e-15); a law 1e-8 too large fails it (any error of the lag, chi, gamma or 1/alpha is far larger)"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 9.3e-07
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 2.85e-07; correct simulators reach dirk 2.1e-07, erk 1.3e-07 (rtol 1e-12), dirk 1.1e-07, erk 1.3e-07 (1e-13), dirk 1.3e-07 and 1.3e-07, erk 1.3e-07 and 1.3e-07 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 7.2e-07, 1.3e-07, 1.3e-07 (1e-11, 1e-12, 1e-13): the estimate + 3 x 2.13e-07"
    control: {kind: amplitude, size: 2.8e-06}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 7.3e-08
    reason: "the elevator's specific force along s3: the reference (bdf, rtol 1.0e-13) has an error estimate of 2.23e-08; correct simulators reach dirk 1.7e-08, erk 1e-08 (rtol 1e-12), dirk 8.7e-09, erk 1e-08 (1e-13), dirk 1e-08 and 1e-08, erk 1e-08 and 1e-08 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 5.5e-08, 1e-08, 1e-08 (1e-11, 1e-12, 1e-13): the estimate + 3 x 1.66e-08"
    control: {kind: amplitude, size: 2.2e-07}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 3.1e-09
    reason: "s2's tension (the tether's own, EA (l - l0 - z)/l0): the reference (bdf, rtol 1.0e-13) has an error estimate of 9.36e-10; correct simulators reach dirk 7e-10, erk 4.2e-10 (rtol 1e-12), dirk 3.7e-10, erk 4.2e-10 (1e-13), dirk 4.2e-10 and 4.2e-10, erk 4.2e-10 and 4.2e-10 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 2.4e-09, 4.2e-10, 4.2e-10 (1e-11, 1e-12, 1e-13): the estimate + 3 x 6.96e-10"
    control: {kind: amplitude, size: 9.3e-09}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 8.5e-09
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 4.43e-09; correct simulators reach dirk 1.3e-09, erk 1.3e-09 (rtol 1e-12), dirk 1.3e-09, erk 1.3e-09 (1e-13), dirk 1.3e-09 and 1.3e-09, erk 1.3e-09 and 1.3e-09 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 1.3e-09, 1.3e-09, 1.3e-09 (1e-11, 1e-12, 1e-13): the estimate + 3 x 1.34e-09"
    control: {kind: amplitude, size: 2.6e-08}
  - name: overshoot_during_crawl
    measure: band-jump
    column: elevator.f_along
    window: {from: 800, to: 1200}   # the law's start (1000 s) at the middle: three periods of the damped 66 s mode either side
    band: {from: 59, to: 73}   # s: the longitudinal mode of the elevator between s2 and s3, damped by the units (66.0 s; undamped 56.2 s)
    expected: zero
    tolerance: 1.0e-6
    bound: lower
    reason: "the kick MHT's start step (2.0e-5 m/s^2) gives the longitudinal mode the units damp (66.0 s, zeta 0.193, 53 s time constant): the change of the 59 to 73 s band's phasor (m/s^2) across the law's start, 200 s either side; measured 4.78e-6 (undamped 1.98e-5; dirk, erk, the peer 4.76e-6 to 4.78e-6); RE's continuous start gives 5.3e-11 (elevator-re-400-series-dampers' start_kick, at most 1e-8): RE lower than MHT; a record with 3 % of that kick (1.4e-7), or a law without the step, fails it"
    control: {kind: amplitude, size: -0.97}
  - name: ringing_after_crawl
    measure: band-jump
    column: elevator.f_along
    window: {from: 5979.8, to: 6379.8}   # the law's end (1000 s + 5179.77 s, its deceleration step) at the middle, as above
    band: {from: 59, to: 73}   # s: the damped longitudinal mode (66.0 s)
    expected: zero
    tolerance: 1.0e-6
    bound: lower
    reason: "the ring MHT's end step (1.0e-5 m/s^2 at 6179.8 s) starts in the damped longitudinal mode: the change of the 59 to 73 s band's phasor (m/s^2) across the law's end, 200 s either side (the ring decays in 53 s: to the run's end the band holds 7.6e-10); measured 2.48e-6 (dirk, erk, the peer 2.40e-6 to 2.48e-6); RE's end leaves 3.2e-10 (elevator-re-400-series-dampers' end_kick, at most 1e-8): RE lower than MHT; a record with 3 % of that ring (7.4e-8), or a law without the step, fails it"
    control: {kind: amplitude, size: -0.97}
