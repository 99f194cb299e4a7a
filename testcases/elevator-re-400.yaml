id: elevator-re-400
description: "space elevator: a 10 m crawl, RE law 1/alpha = 400 s, Dt = 1000 s, gamma 4, after a 1000 s settling lag (t_F = 5317 s), four masses on massless Kevlar tethers"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md):
# lower platform, space station, elevator, upper platform on three massless
# tension-only tethers, undamped: the contrast to
# elevator-re-400-series-dampers, the same crawl with the report's series
# dampers. Representative values, the report gives none: station
# 2.4e+5 kg; elevator 5000 kg, 1 km above the station; upper platform
# 1.0e+4 kg at the top of the 10 km upper tether (s2 + s3); lower tether s1
# 10 km; the lower platform's 10 496.6 kg puts the system CM at the station
# in the stretched equilibrium (solved with GSL's Brent root finder:
# tests/simulator/test_elevator.c). Tethers Kevlar 29, 1 mm, E = 70 GPa:
# EA = E pi d^2/4 = 54 977.87 N. The orbit: the data base's elevator-orbit
# (400 km circular, 28.5 deg, J2).
# The crawl: s2's unstretched length grows by dl(t - 1000 s) of the RE law
# (9.9232863110544312 m: the commanded crawl that moves the elevator 10 m
# from the station in the static stretched equilibrium, solved with GSL's
# Brent root finder, tb_system_crawl_distance_for, asserted in
# tests/simulator/test_elevator.c; 10 m commanded would travel 10.077 m;
# 1/alpha = 400 s, gamma = 4, Dt = 1000 s), s3's shrinks by as much;
# the law's duration to within tau = 1e-3 of the end is t_c, so t_F = 1000 s
# + t_c = 5317 s (the report's Fig.: DESIGN.md section 6).
orbit: elevator-orbit
system: elevator1   # the data base's four masses on massless tethers s1, s2, s3 (testcases/database.yaml; tetherbench database elevator1)
crawl: {law: re, distance: 9.9232863110544312, alpha_inv: 400, gamma: 4, delay: 1000, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 12000
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s (tb_system_linear_modes, equatorial)
  integrator: auto
  rtol: 1.0e-13   # the station's acceleration differs by 2.4e-2 of its largest between rtol 1e-10 and 1e-9, 5.4e-7 between 1e-13 and 1e-12
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: re-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's unstretched length against the RE law's closed form dl'(t - 1000 s): the same formula here, deviation 0 (written with 17 digits); 1e-9 allows another evaluation of the closed form (rounding ~1e-15); a law 1e-8 too large fails it (any error of the lag, Dt, gamma or 1/alpha is far larger)"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 1.0e-06
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 4.64e-07; correct simulators reach dirk 1.5e-07, erk 1.7e-07 (rtol 1e-12), dirk 1.5e-07, erk 1.5e-07 (1e-13), 3.1e-08 and 4e-08 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 1.66e-07"
    control: {kind: amplitude, size: 3.0e-06}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 3.3e-08
    reason: "the elevator's specific force along s3: the reference (bdf, rtol 1.0e-13) has an error estimate of 7.98e-09; correct simulators reach dirk 6.9e-09, erk 7.7e-09 (rtol 1e-12), dirk 6.6e-09, erk 6.7e-09 (1e-13), 1.4e-09 and 1.4e-09 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 7.74e-09"
    control: {kind: amplitude, size: 9.9e-08}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 4.1e-09
    reason: "s2's tension: the reference (bdf, rtol 1.0e-13) has an error estimate of 2.16e-09; correct simulators reach dirk 5.6e-10, erk 5.9e-10 (rtol 1e-12), dirk 5.5e-10, erk 5.5e-10 (1e-13), 1.1e-10 and 1.5e-10 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 5.9e-10"
    control: {kind: amplitude, size: 1.2e-08}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 7.6e-09
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 5.47e-09; correct simulators reach dirk 6.9e-10, erk 6.6e-10 (rtol 1e-12), dirk 6.9e-10, erk 6.5e-10 (1e-13), 1.6e-10 and 4.4e-10 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3.1 x 6.89e-10 (the rule's 3 x would give 7.5e-09; not loosened)"
    control: {kind: amplitude, size: 2.3e-08}
  - name: crawl_end_time
    measure: crossing-time
    column: s2.l0
    level: 9.913363024743377   # (1 - tau) x the commanded 9.9232863110544312 m: the law's end as its duration defines it
    expected: 5317
    tolerance: 0.0019
    reason: "the time the controlled length of s2 comes within tau = 1e-3 of its end (t_F: the law's duration + the 1000 s lag) against the report's 5317 s, within the issue's 10 s; linear interpolation between the 5 s rows errs by under 1e-3 s there; a clock or a law 15 s late fails it"
    control: {kind: frequency, size: 0.0028}
  - name: travel_after_crawl
    measure: mean-change
    column: s2.length
    window: {from: 5817.4, to: 11371.0}   # one orbital period (5553.6 s) from 500 s after the crawl's end
    expected: 10
    tolerance: 1.0e-2
    reason: "the elevator-station distance's change averaged over one orbital period after the crawl against the 10 m the pre-solved command travels in the static equilibrium: the issue's 1 %; the period averages the J2 ripple (5 cm peak to peak), and the mean of the librating system lies about 1 cm below the static value (9.9909 m measured); a travel 1.5 % long fails it"
    control: {kind: amplitude, size: 1.5e-2}
  - name: station_accel_change
    measure: max-change
    column: station.fx
    expected: zero
    tolerance: 9.80665e-5
    reason: "the largest change of the station's radial specific force over the run (the crawl's reaction and the J2-driven libration) below the issue's 1e-5 g (9.80665e-5 m/s^2); measured 9.9e-8 g; a station accelerated 111 times as hard fails it"
    control: {kind: amplitude, size: 110}
  - name: swing_after_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 5317.4, to: 12000}   # from the crawl's end t_F to the run's end
    band: {from: 600, to: 700}   # s: the elevator's in-plane swing between s2 and s3 (653 s, tb_system_linear_modes)
    expected: zero
    tolerance: 1.0e-6
    reason: "the swing the crawl leaves in the elevator's along-tether acceleration (m/s^2, Hann, the largest line with a period of 600 to 700 s), at most 1e-6: 1/alpha = 400 s is slow against the swing's 653 s period (measured 1.0e-7; 1/alpha = 200 s leaves 5.5e-6 and 100 s 2.5e-5 with the series units, elevator-re-200 and -100, the threshold 5 times below); a record with 11 times its swing fails it"
    control: {kind: amplitude, size: 11}
  - name: ringing_after_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 5317.4, to: 12000}   # from the crawl's end t_F to the run's end
    band: {from: 50, to: 62}   # s: the longitudinal mode of the elevator between s2 and s3 (56.2 s)
    expected: zero
    tolerance: 1.0e-9
    reason: "the ringing of the longitudinal mode after the crawl (m/s^2, Hann, the largest line with a period of 50 to 62 s), at most 1e-9 (1e-4 of the law's peak acceleration): RE's acceleration is continuous and leaves 1.3e-11 (dirk, erk at 1e-12: under 1e-10); MHT's steps leave 2.9e-5 on this undamped system (re_against_mht_and_the_re_time_constants, test_elevator.c; with the units: elevator-re-400-series-dampers, elevator-re-vs-mht): RE lower than MHT; a record with 101 times this ringing fails it"
    control: {kind: amplitude, size: 100}
  - name: overshoot_during_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 1000, to: 5317.4}   # the manoeuvre: the law's start to t_F
    band: {from: 50, to: 62}   # s: the longitudinal mode of the elevator between s2 and s3 (56.2 s)
    expected: zero
    tolerance: 1.0e-9
    reason: "the elevator's longitudinal acceleration overshooting the law's during the manoeuvre (m/s^2, Hann, the largest line of 50 to 62 s), at most 1e-9 (8e-5 of the law's peak 1.297e-5): RE's acceleration starts continuously and leaves 4.2e-11 (dirk, erk at rtol 1e-12: 4.5e-11); MHT's start step (2.0e-5) rings this undamped mode by about the step (overshoot 1.06 of its peak in re_against_mht_and_the_re_time_constants): RE lower than MHT; a record with 31 times this overshoot fails it"
    control: {kind: amplitude, size: 30}
  - name: rest_gravity_gradient
    measure: mean
    column: elevator.f_along
    window: {from: 0, to: 500}   # before the crawl (RE's dl'' is under 1e-10 m/s^2 there)
    # -f_e of the relative equilibrium (docs/cases.md, "Initial state", step 1):
    # -(t_e + n^2 d - <t>) with g_X(r) = -mu/r^2 (1 + 1.5 J2 (Re/r)^2) on the
    # equator, t_e = g_X(R + d) - g_X(R) = 2.5857448115811366e-3 m/s^2,
    # n^2 = 1.2818316978560005e-6 1/s^2, d = 1007.3925602318577 m (the
    # elevator's offset from the CM), <t> = -4.4696357451981734e-6 m/s^2
    # (tetherbench show elevator-re-400 --initial-state); that is 3 n^2 d
    # (3.8739231e-3) times 1 + eps + <x^2>/(R d) - d/R + ... = 1.00196
    # (eps = J2 (Re/R)^2 = 9.586e-4: 3 n^2 (1 + eps) at the equator; the
    # tidal field's curvature over the 20 km system, <x^2>/(R d) = 1.150e-3
    # and d/R = 1.49e-4)
    expected: -3.8815221632158402e-3
    tolerance: 1.0e-4
    # The J2-driven libration from rest (the vertical is not an equilibrium of
    # the inclined J2 field) makes the reading drift as t^2: 1.5e-4 of it by
    # 500 s, 7.6e-4 by 1000 s, so the window ends at 500 s.
    reason: "the elevator's accelerometer at rest along its tether against the gravity gradient at its distance from the CM (J2 and the field's curvature included): measured -3.88133857e-3 m/s^2, 4.7e-5 above it, the J2-driven libration; 1e-4 is twice that and a tenth of J2's eps (9.6e-4) or the curvature's 1.15e-3, so 3 n^2 d (1 + eps) without the curvature, or without J2, fails; a reading 2e-4 high fails it"
    control: {kind: amplitude, size: 2.0e-4}
  - name: rest_libration_ripple
    measure: max-change
    column: elevator.f_along
    window: {from: 0, to: 500}   # before the crawl, as rest_gravity_gradient
    expected: zero
    tolerance: 1.0e-6
    reason: "the at-rest reading's largest change over the window (m/s^2): the libration J2 drives from rest at 28.5 deg, measured 6.0e-7 (1.5e-4 of the reading; the longitudinal and swing modes start at rest in the relative equilibrium); 1e-6 leaves 1.7 times that, and a longitudinal ring of 0.04 mm (the 56 s mode at 5e-7 m/s^2, 1e-6 peak to peak) reaches it; a ripple twice as large fails it"
    control: {kind: amplitude, size: 1.0}
