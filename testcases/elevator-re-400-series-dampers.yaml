id: elevator-re-400-series-dampers
description: "space elevator: elevator-re-400 with the seed report's longitudinal damper in series with every segment (a unit of a spring of the segment's stiffness beside the dashpot tuned to its two-body mode), the crawl re-solved for 10 m travelled"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md) as
# elevator-re-400, each tether with the report's damper arrangement: a unit
# (a spring kd beside a dashpot c) in series with the tether's elastic part
# (docs/analytic/longitudinal-damper.md, "The damper in series"). The unit's
# deformation z takes the tension, c z' = T - kd z, T = EA (l - l0 - z)/l0.
# Tuned as the report says, "to the frequencies of the associated tether
# segments at the start": kd = EA/l0, so that each unit deforms as much as
# its tether stretches in the equilibrium, and the series rule's dashpot
# for the segment's two-body mode (reduced mass m_r of its end bodies,
# omega0 = sqrt(kd/m_r)): c = 2^(3/4) kd/omega0 (`tetherbench analytic
# damper-dumbbell m1=.. m2=.. EA=.. length=.. damper_stiffness=..
# arrangement=series`: dashpot_tuned), damping ratio 0.2071 for that mode
# alone: s1 kd 5.4977871437821379 N/m, m_r 10 056.75 kg,
# c 395.45355523833092 N s/m; s2 kd 54.977871437821379 N/m, m_r 4 897.96 kg,
# c 872.71821059999843 N s/m; s3 kd 6.1086523819801532 N/m, m_r 3 333.33 kg,
# c 239.98526408120756 N s/m. Representative values, the report gives none:
# station 2.4e+5 kg; elevator 5000 kg, 1 km above the station; upper
# platform 1.0e+4 kg at the top of the 10 km upper tether (s2 + s3); lower
# tether s1 10 km; the lower platform's 10 496.6 kg as in elevator-re-400
# (the units double every segment's static stretch, so the CM now
# lies 0.1285 m below the station, against 1.6 mm undamped; tetherbench show
# elevator-re-400-series-dampers --initial-state). Tethers Kevlar 29, 1 mm, E = 70 GPa:
# EA = E pi d^2/4 = 54 977.87 N. The orbit: the data base's elevator-orbit
# (400 km circular, 28.5 deg, J2).
# The crawl: s2's unstretched length grows by dl(t - 1000 s) of the RE law
# (1/alpha = 400 s, gamma = 4, Dt = 1000 s), s3's shrinks by as much, over
# 9.9194807616132774 m: the commanded crawl that moves the elevator 10 m from
# the station in the static stretched equilibrium with the units' static
# deformation T/kd included, solved with GSL's Brent root finder to 1e-12
# of the travel (tb_system_crawl_distance_for, asserted in
# tests/simulator/test_damper.c, crawl_presolve_includes_the_units); the
# undamped elevator's 9.9232863110544312 m would travel 10.0038 m here;
# t_F = 1000 s + t_c = 5317 s as in elevator-re-400.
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
crawl: {law: re, distance: 9.9194807616132774, alpha_inv: 400, gamma: 4, delay: 1000, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 12000
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s undamped
  integrator: auto
  rtol: 1.0e-13   # as elevator-re-400
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: re-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's unstretched length against the RE law's closed form dl'(t - 1000 s): the same formula here, deviation 0 (written with 17 digits; the independent peer's too); 1e-9 allows another evaluation of the closed form (rounding ~1e-15); a law 1e-8 too large fails it (any error of the lag, Dt, gamma or 1/alpha is far larger)"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 2.1e-08
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 1.2e-08; correct simulators reach dirk 2.3e-09, erk 2e-09 (rtol 1e-12), dirk 2.7e-09, erk 1.8e-09 (1e-13), dirk 2.5e-09 and 3e-09, erk 1.5e-09 and 2e-09 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 2.8e-09, 1.7e-09, 1.6e-09 (1e-11, 1e-12, 1e-13): the estimate + 3 x 2.95e-09"
    control: {kind: amplitude, size: 6.3e-08}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 1.4e-09
    reason: "the elevator's specific force along s3: the reference (bdf, rtol 1.0e-13) has an error estimate of 8.49e-10; correct simulators reach dirk 1.5e-10, erk 1.4e-10 (rtol 1e-12), dirk 1.5e-10, erk 1.2e-10 (1e-13), dirk 1.5e-10 and 2e-10, erk 9.9e-11 and 1.4e-10 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 1.7e-10, 1.1e-10, 1.1e-10 (1e-11, 1e-12, 1e-13): the estimate + 2.8 x 1.99e-10 (the rule's 3 x would give 1.45e-09; not loosened)"
    control: {kind: amplitude, size: 4.2e-09}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 8.9e-11
    reason: "s2's tension (the tether's own, EA (l - l0 - z)/l0): the reference (bdf, rtol 1.0e-13) has an error estimate of 5.82e-11; correct simulators reach dirk 9.6e-12, erk 7e-12 (rtol 1e-12), dirk 1e-11, erk 7.9e-12 (1e-13), dirk 7.7e-12 and 8e-12, erk 6.6e-12 and 7.9e-12 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 1e-11, 7.1e-12, 6.8e-12 (1e-11, 1e-12, 1e-13): the estimate + 3 x 1.04e-11"
    control: {kind: amplitude, size: 2.7e-10}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 1.0e-08
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 7.41e-09; correct simulators reach dirk 8.7e-10, erk 8.3e-10 (rtol 1e-12), dirk 8.7e-10, erk 8.4e-10 (1e-13), dirk 8.4e-10 and 8.3e-10, erk 8.4e-10 and 8.4e-10 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 8.3e-10, 8.4e-10, 8.3e-10 (1e-11, 1e-12, 1e-13): the estimate + 3 x 8.72e-10"
    control: {kind: amplitude, size: 3.0e-08}
  - name: crawl_end_time
    measure: crossing-time
    column: s2.l0
    level: 9.9095612808516638   # (1 - tau) x the commanded 9.9194807616132774 m: the law's end as its duration defines it
    expected: 5317
    tolerance: 0.0019
    reason: "the time the controlled length of s2 comes within tau = 1e-3 of its end (t_F: the law's duration + the 1000 s lag) against the report's 5317 s, within the issue's 10 s (measured 5317.378 s: the law's, as elevator-re-400's; the independent peer's the same); linear interpolation between the 5 s rows errs by under 1e-3 s there; a clock or a law 15 s late fails it"
    control: {kind: frequency, size: 0.0028}
  - name: travel_after_crawl
    measure: mean-change
    column: s2.length
    window: {from: 5817.4, to: 11371.0}   # one orbital period (5553.6 s) from 500 s after the crawl's end
    expected: 10
    tolerance: 1.0e-2
    reason: "the elevator-station distance's change averaged over one orbital period after the crawl against the 10 m the pre-solved command travels in the static equilibrium with the units: the issue's 1 %; measured 9.9821 m (the independent peer: 9.9821 m, rtol 1e-11 to 1e-13): the librating system's mean lies 1.8 cm below the static value, twice elevator-re-400's 0.9 cm, as the units double s2's compliance (the J2 ripple too: 9.9 cm peak to peak); a travel 1.5 % long fails it"
    control: {kind: amplitude, size: 1.5e-2}
  - name: station_accel_change
    measure: max-change
    column: station.fx
    expected: zero
    tolerance: 9.80665e-5
    reason: "the largest change of the station's radial specific force over the run (the crawl's reaction and the J2-driven libration) below the issue's 1e-5 g (9.80665e-5 m/s^2); measured 9.8e-8 g (9.59e-7 m/s^2, elevator-re-400's 1.14e-6; the independent peer 9.59e-7); a station accelerated 111 times as hard fails it"
    control: {kind: amplitude, size: 110}
  - name: swing_after_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 5317.4, to: 12000}   # from the crawl's end t_F to the run's end
    band: {from: 600, to: 700}   # s: the elevator's in-plane swing between s2 and s3 (653 s)
    expected: zero
    tolerance: 1.0e-6
    reason: "the swing the crawl leaves in the elevator's along-tether acceleration (m/s^2, Hann, the largest line with a period of 600 to 700 s: the in-plane swing between s2 and s3, 653 s, which the longitudinal units do not damp), at most 1e-6: measured 1.04e-7 (elevator-re-400: 1.0e-7; the independent peer 1.04e-7); a record with 11 times its swing fails it"
    control: {kind: amplitude, size: 11}
  - name: ringing_after_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 5317.4, to: 12000}   # from the crawl's end t_F to the run's end
    band: {from: 59, to: 73}   # s: the damped longitudinal mode (66.0 s; undamped 56.2 s)
    expected: zero
    tolerance: 1.0e-9
    reason: "the ringing of the longitudinal mode after the crawl (m/s^2, Hann, the largest line with a period of 59 to 73 s: the units move the undamped 56.2 s mode to 66.0 s and damp it at zeta 0.193, a linear chain of the four masses along the vertical), at most 1e-9 as elevator-re-400's: measured 3.0e-12 (the independent peer 3.0e-12), a quarter of the undamped case's 1.3e-11; a record with 401 times this ringing fails it"
    control: {kind: amplitude, size: 400}
  - name: overshoot_during_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 1000, to: 5317.4}   # the manoeuvre: the law's start to t_F
    band: {from: 59, to: 73}
    expected: zero
    tolerance: 1.0e-9
    reason: "the elevator's longitudinal acceleration overshooting the law's during the manoeuvre (m/s^2, Hann, the largest line of 59 to 73 s, the damped mode's 66.0 s), at most 1e-9 as elevator-re-400's: measured 4.5e-11 (the independent peer 4.5e-11; RE's continuous start leaves little to damp: elevator-re-400 4.2e-11 in its own band); a record with 31 times this overshoot fails it"
    control: {kind: amplitude, size: 30}
  - name: rest_gravity_gradient
    measure: mean
    column: elevator.f_along
    window: {from: 0, to: 500}   # before the crawl
    # -(t_e + n^2 d - <t>) as elevator-re-400's (docs/cases.md, "Initial
    # state", step 1), at this case's equilibrium (tetherbench show
    # elevator-re-400-series-dampers --initial-state): t_e = g_X(R + d) -
    # g_X(R) = 2.6053252185937079e-3 m/s^2, n^2 = 1.2818317075229856e-6
    # 1/s^2, d = 1015.0227005698086 m (the elevator's offset from the CM: 7.6 m
    # more than undamped, s2's unit), <t> = -4.5351598930662944e-6 m/s^2
    # (40-digit arithmetic)
    expected: -3.9109486599327642e-3
    tolerance: 1.0e-4
    reason: "the elevator's accelerometer at rest along its tether against the gravity gradient at its distance from the CM in the equilibrium with the units' static deformation: measured -3.9107723e-3 m/s^2 (the independent peer the same), 4.5e-5 above it (the J2-driven libration, as elevator-re-400's 4.7e-5); 1e-4 is twice that; the equilibrium without the units' deformation (elevator-re-400's value, -3.8815e-3) is 7.5e-3 off and fails; a reading 2e-4 high fails it"
    control: {kind: amplitude, size: 2.0e-4}
  - name: rest_libration_ripple
    measure: max-change
    column: elevator.f_along
    window: {from: 0, to: 500}   # before the crawl
    expected: zero
    tolerance: 1.0e-6
    reason: "the at-rest reading's largest change over the window (m/s^2): the libration J2 drives from rest at 28.5 deg, measured 5.8e-7 (the independent peer 5.8e-7; elevator-re-400: 6.0e-7; the longitudinal and swing modes start at rest in the relative equilibrium, the units at their static deformation); 1e-6 leaves 1.7 times that; a ripple twice as large fails it"
    control: {kind: amplitude, size: 1.0}
  - name: start_kick
    measure: band-jump
    column: elevator.f_along
    window: {from: 800, to: 1200}   # the law's start (1000 s) at the middle: three periods of the damped 66 s mode either side
    band: {from: 59, to: 73}   # s: the damped longitudinal mode (66.0 s)
    expected: zero
    tolerance: 1.0e-8
    reason: "the kick RE's start gives the damped longitudinal mode (m/s^2, the change of the 59 to 73 s band's phasor across the law's start, 200 s either side), at most 1e-8: RE's acceleration starts continuously, measured 5.3e-11 (dirk, erk 5.3e-11 to 5.6e-11, the peer 5.3e-11); MHT's start step leaves 4.78e-6 (elevator-re-vs-mht's overshoot_during_crawl, at least 1e-6): RE lower than MHT; a start step of 0.3 % of the law's peak (1.297e-5 m/s^2) reaches it; a record with 201 times this kick fails it"
    control: {kind: amplitude, size: 200}
  - name: end_kick
    measure: band-jump
    column: elevator.f_along
    window: {from: 5117.4, to: 5517.4}   # the crawl's end t_F at the middle, as start_kick
    band: {from: 59, to: 73}   # s: the damped longitudinal mode (66.0 s)
    expected: zero
    tolerance: 1.0e-8
    reason: "the ring RE's end leaves in the damped longitudinal mode (m/s^2, the change of the 59 to 73 s band's phasor across t_F, 200 s either side), at most 1e-8: RE's deceleration fades continuously, measured 3.2e-10 (dirk, erk 2.8e-10 to 3.2e-10, the peer 3.2e-10); MHT's end step leaves 2.48e-6 (elevator-re-vs-mht's ringing_after_crawl, at least 1e-6): RE lower than MHT; a record with 201 times this ring fails it"
    control: {kind: amplitude, size: 200}
