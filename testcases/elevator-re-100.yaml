id: elevator-re-100
description: "space elevator: a 10 m crawl, RE law 1/alpha = 100 s, Dt = 500 s, gamma 4, after a 1000 s settling lag (t_F = 2329 s), four masses on massless Kevlar tethers with the seed report's longitudinal damper in series with every segment"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md):
# lower platform, space station, elevator, upper platform on three massless
# tension-only tethers, each with the report's damper arrangement: a unit
# (a spring kd beside a dashpot c) in series with the tether's elastic part
# (docs/analytic/longitudinal-damper.md, "The damper in series"), the units
# of elevator-re-400-series-dampers. The unit's deformation z takes the
# tension, c z' = T - kd z, T = EA (l - l0 - z)/l0. Tuned as the report
# says, "to the frequencies of the associated tether segments at the
# start": kd = EA/l0, and the series rule's dashpot for the segment's
# two-body mode (reduced mass m_r of its end bodies, omega0 = sqrt(kd/m_r)):
# c = 2^(3/4) kd/omega0 (`tetherbench analytic damper-dumbbell m1=.. m2=..
# EA=.. length=.. damper_stiffness=.. arrangement=series`: dashpot_tuned):
# s1 kd 5.4977871437821379 N/m, m_r 10 056.75 kg, c 395.45355523833092 N s/m;
# s2 kd 54.977871437821379 N/m, m_r 4 897.96 kg, c 872.71821059999843 N s/m;
# s3 kd 6.1086523819801532 N/m, m_r 3 333.33 kg, c 239.98526408120756 N s/m.
# Lateral motion is left undamped, as in the report. Representative
# values, the report gives none: station 2.4e+5 kg; elevator 5000 kg, 1 km
# above the station; upper platform 1.0e+4 kg at the top of the 10 km upper
# tether (s2 + s3); lower tether s1 10 km; the lower platform's 10 496.6 kg
# as in elevator-re-400 (the units double every segment's static stretch,
# so the CM lies 0.1285 m below the station; tetherbench show
# elevator-re-100 --initial-state). Tethers Kevlar 29, 1 mm, E = 70 GPa:
# EA = E pi d^2/4 = 54 977.87 N. The orbit: the data base's elevator-orbit
# (400 km circular, 28.5 deg, J2). The undamped contrast is the pair
# elevator-re-400 / elevator-re-400-series-dampers.
# The crawl: s2's unstretched length grows by dl(t - 1000 s) of the RE law
# (1/alpha = 100 s, gamma = 4, Dt = 500 s), s3's shrinks by as much, over
# 9.9194807616132774 m: the commanded crawl that moves the elevator 10 m from
# the station in the static stretched equilibrium with the units' static
# deformation T/kd included, solved with GSL's Brent root finder to 1e-12
# of the travel (tb_system_crawl_distance_for, asserted in
# tests/simulator/test_damper.c, crawl_presolve_includes_the_units; the
# static equilibrium does not depend on the law); the undamped elevator's
# 9.9232863110544312 m would travel 10.0038 m here; the law's duration to
# within tau = 1e-3 of the end is t_c, so t_F = 1000 s + t_c = 2329 s
# (the report's Fig.: DESIGN.md section 6).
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
crawl: {law: re, distance: 9.9194807616132774, alpha_inv: 100, gamma: 4, delay: 500, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 10000
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s undamped, 66.0 s with the units
  integrator: auto
  rtol: 1.0e-13   # as elevator-re-400 and elevator-re-400-series-dampers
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
    tolerance: 3.4e-07
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 2.23e-07; correct simulators reach dirk 3.6e-08, erk 3e-08 (rtol 1e-12), dirk 3.6e-08, erk 3e-08 (1e-13), dirk 3e-08 and 3e-08, erk 3e-08 and 3e-08 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 3.1e-08, 3e-08, 3e-08 (1e-11, 1e-12, 1e-13): the estimate + 3 x 3.58e-08"
    control: {kind: amplitude, size: 1.0e-06}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 3.8e-08
    reason: "the elevator's specific force along s3: the reference (bdf, rtol 1.0e-13) has an error estimate of 2.5e-08; correct simulators reach dirk 4.3e-09, erk 3.5e-09 (rtol 1e-12), dirk 4.2e-09, erk 3.5e-09 (1e-13), dirk 3.5e-09 and 3.5e-09, erk 3.5e-09 and 3.5e-09 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 3.6e-09, 3.5e-09, 3.5e-09 (1e-11, 1e-12, 1e-13): the estimate + 3 x 4.25e-09"
    control: {kind: amplitude, size: 1.1e-07}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 1.8e-09
    reason: "s2's tension (the tether's own, EA (l - l0 - z)/l0): the reference (bdf, rtol 1.0e-13) has an error estimate of 1.18e-09; correct simulators reach dirk 1.9e-10, erk 1.6e-10 (rtol 1e-12), dirk 1.9e-10, erk 1.6e-10 (1e-13), dirk 1.6e-10 and 1.6e-10, erk 1.6e-10 and 1.6e-10 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 1.6e-10, 1.6e-10, 1.6e-10 (1e-11, 1e-12, 1e-13): the estimate + 3 x 1.9e-10"
    control: {kind: amplitude, size: 5.4e-09}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 6.7e-09
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 4.12e-09; correct simulators reach dirk 8.6e-10, erk 8.1e-10 (rtol 1e-12), dirk 8.5e-10, erk 8.1e-10 (1e-13), dirk 8.2e-10 and 8.1e-10, erk 8.1e-10 and 8.2e-10 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 8.1e-10, 8.1e-10, 8.1e-10 (1e-11, 1e-12, 1e-13): the estimate + 3 x 8.58e-10"
    control: {kind: amplitude, size: 2.0e-08}
  - name: crawl_end_time
    measure: crossing-time
    column: s2.l0
    level: 9.9095612808516638   # (1 - tau) x the commanded 9.9194807616132774 m: the law's end as its duration defines it
    expected: 2329
    tolerance: 0.0043
    reason: "the time the controlled length of s2 comes within tau = 1e-3 of its end (t_F: the law's duration + the 1000 s lag) against the report's 2329 s, within the issue's 10 s (measured 2329.357 s: the law's, as without the units; the independent peer's the same); linear interpolation between the 5 s rows errs by under 1e-3 s there; a clock or a law 15 s late fails it"
    control: {kind: frequency, size: 0.0064}
  - name: travel_after_crawl
    measure: mean-change
    column: s2.length
    window: {from: 2829.3, to: 8382.9}   # one orbital period (5553.6 s) from 500 s after the crawl's end
    expected: 10
    tolerance: 1.0e-2
    reason: "the elevator-station distance's change averaged over one orbital period after the crawl against the 10 m the pre-solved command travels in the static equilibrium with the units: the issue's 1 %; measured 9.9806 m (the independent peer: 9.9806 m, rtol 1e-11 to 1e-13): the librating system's mean lies 1.9 cm below the static value (9.9903 m without the units), as the units double s2's compliance (the J2 ripple too: 10.7 cm peak to peak); a travel 1.5 % long fails it"
    control: {kind: amplitude, size: 1.5e-2}
  - name: station_accel_change
    measure: max-change
    column: station.fx
    expected: zero
    tolerance: 9.80665e-5
    reason: "the largest change of the station's radial specific force over the run (the crawl's reaction and the J2-driven libration) below the issue's 1e-5 g (9.80665e-5 m/s^2); measured 4.2e-7 g (4.07e-6 m/s^2; 4.1e-7 g without the units; the independent peer the same); a station accelerated 31 times as hard fails it"
    control: {kind: amplitude, size: 30}
  - name: swing_after_crawl
    measure: band-amplitude
    column: elevator.f_along
    window: {from: 2329.3, to: 10000}   # from the crawl's end t_F to the run's end
    band: {from: 600, to: 700}   # s: the elevator's in-plane swing between s2 and s3 (653 s, tb_system_linear_modes), which the longitudinal units do not damp
    expected: zero
    tolerance: 1.0e-6
    bound: lower
    reason: "the swing the crawl leaves in the elevator's along-tether acceleration (m/s^2, Hann, the largest line of 600 to 700 s) at least 1e-6: a law near the swing's period or faster drives it (the climb's Coriolis force), which the longitudinal units leave undamped (measured 2.49e-5, the peer the same; 2.5e-5 undamped; 1/alpha = 400 s with the units leaves 1.04e-7, the threshold 10 times that); a simulator without the Coriolis coupling or the crawl's reaction fails, as does this record with 3 % of its swing"
    control: {kind: amplitude, size: -0.97}
