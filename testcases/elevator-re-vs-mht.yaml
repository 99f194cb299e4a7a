id: elevator-re-vs-mht
description: "space elevator, RE against MHT: a 10 m crawl, MHT law (reconstructed) 1/alpha = 400 s, gamma 4, 80 % at constant speed, after a 1000 s settling lag (t_F = 6135 s), four masses on massless Kevlar tethers; its overshoot and ringing bounded below by RE's (elevator-re-400)"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md):
# lower platform, space station, elevator, upper platform on three massless
# tension-only tethers, undamped (the report's series dampers are not
# modelled). Representative values, the report gives none: station
# 2.4e+5 kg; elevator 5000 kg, 1 km above the station; upper platform
# 1.0e+4 kg at the top of the 10 km upper tether (s2 + s3); lower tether s1
# 10 km; the lower platform's 10 496.6 kg puts the system CM at the station
# in the stretched equilibrium (solved with GSL's Brent root finder:
# tests/simulator/test_elevator.c). Tethers Kevlar 29, 1 mm, E = 70 GPa:
# EA = E pi d^2/4 = 54 977.87 N. The orbit: the data base's elevator-orbit
# (400 km circular, 28.5 deg, J2).
# The crawl: s2's unstretched length grows by dl(t - 1000 s) of the MHT law
# as the analytic library reconstructs it (10 m, 1/alpha = 400 s, gamma = 4,
# chi = 0.2: 80 % of the distance at constant speed), s3's shrinks by as
# much. The report's RE-vs-MHT run: its RE half (1/alpha = 400 s, gamma 4,
# Dt = 1000 s, the same lag) is elevator-re-400, whose measured overshoot
# and ringing this case's lower bounds are stated against; the
# law's duration to within tau = 1e-3 of the end is t_c = 5135 s, so
# t_F = 1000 s + t_c = 6135 s. The law's acceleration steps at its start
# and end ring the undamped longitudinal modes far harder than RE does, and
# their phase error grows over the run: the reference's error estimate is
# 3.0e-4 of the station's largest acceleration here, 5.4e-7 for RE 400 s.
orbit: elevator-orbit
system: elevator1   # the data base's four masses on massless tethers s1, s2, s3 (testcases/database.yaml; tetherbench database elevator1)
crawl: {law: mht, distance: 10, alpha_inv: 400, gamma: 4, chi: 0.2, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 12000
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s (tb_system_linear_modes, equatorial)
  integrator: auto
  rtol: 1.0e-13   # the station's acceleration differs by 2.4e-2 of its largest between rtol 1e-10 and 1e-9, 5.4e-7 between 1e-13 and 1e-12
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: mht-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's unstretched length against the MHT law's closed form dl'(t - 1000 s): the same formula here, deviation 0 (written with 17 digits); 1e-9 allows another evaluation of the closed form (rounding ~1e-15); a law 1e-8 too large fails it (any error of the lag, chi, gamma or 1/alpha is far larger)"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 0.00084
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 0.000305; correct simulators reach dirk 0.00018, erk 5.2e-05 (rtol 1e-12), dirk 1.8e-05, erk 5.2e-05 (1e-13), 1.5e-06 and 9.7e-07 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 0.000178"
    control: {kind: amplitude, size: 0.0025}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 5.9e-05
    reason: "the elevator's specific force along s3: the reference (bdf, rtol 1.0e-13) has an error estimate of 2.13e-05; correct simulators reach dirk 1.2e-05, erk 3.6e-06 (rtol 1e-12), dirk 1.3e-06, erk 3.6e-06 (1e-13), 1.1e-07 and 6.8e-08 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 1.24e-05"
    control: {kind: amplitude, size: 0.00018}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 2.6e-06
    reason: "s2's tension: the reference (bdf, rtol 1.0e-13) has an error estimate of 9.28e-07; correct simulators reach dirk 5.4e-07, erk 1.6e-07 (rtol 1e-12), dirk 5.5e-08, erk 1.6e-07 (1e-13), 4.7e-09 and 3e-09 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 5.41e-07"
    control: {kind: amplitude, size: 7.8e-06}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 4.4e-10
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 1.5e-10; correct simulators reach dirk 9e-11, erk 3.9e-11 (rtol 1e-12), dirk 2.7e-11, erk 3.4e-11 (1e-13), 1.9e-11 and 6.4e-12 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 9.03e-11"
    control: {kind: amplitude, size: 1.3e-09}
  - name: overshoot_during_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 1000, to: 6135.1}   # the manoeuvre: the law's start to t_F
    band: {from: 50, to: 62}   # s: the longitudinal mode of the elevator between s2 and s3 (56.2 s)
    expected: zero
    tolerance: 1.0e-6
    bound: lower
    reason: "the elevator's longitudinal acceleration overshooting the law's during the manoeuvre (m/s^2, Hann, the largest line of 50 to 62 s): MHT's start step (2.0e-5 m/s^2) rings the undamped 56 s mode by about the step, measured 2.01e-5 (dirk, erk 2.01e-5); RE's continuous start leaves 4.2e-11 (elevator-re-400's overshoot_during_crawl, at most 1e-9): RE lower than MHT; a record with 3 % of that overshoot (6e-7), or a law without the step, fails it"
    control: {kind: amplitude, size: -0.97}
  - name: ringing_after_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 6135.1, to: 12000}   # from the crawl's end t_F to the run's end
    band: {from: 50, to: 62}   # s: the longitudinal mode of the elevator between s2 and s3 (56.2 s)
    expected: zero
    tolerance: 1.0e-6
    bound: lower
    reason: "the ringing of the longitudinal mode after the crawl (m/s^2, Hann, the largest line with a period of 50 to 62 s): MHT's acceleration steps at its start and end (2.0e-5 and 1.0e-5 m/s^2) ring the undamped mode by about the step (measured 2.92e-5); RE's continuous acceleration leaves 1.3e-11 (elevator-re-400's ringing_after_crawl, at most 1e-9): RE lower than MHT; a record with 3 % of that ringing (8.8e-7), or a law without the steps, fails it"
    control: {kind: amplitude, size: -0.97}
