id: elevator-mimcl-2m
description: "space elevator: a 2 m crawl (travelled), MIMCL law (reconstructed) 1/alpha = 400 s, gamma 4, 80 % at constant speed, after a 1000 s settling lag (t_F = 4427 s), four masses on massless Kevlar tethers with the seed report's longitudinal damper in series with every segment"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md),
# as elevator-re-400-series-dampers: lower platform, space station,
# elevator, upper platform on three massless tension-only tethers, each
# with the report's damper in series (a unit of kd = EA/l0 beside the
# series rule's dashpot c = 2^(3/4) kd/omega0 for the segment's two-body
# mode, docs/analytic/longitudinal-damper.md, "The damper in series";
# `tetherbench analytic damper-dumbbell ... arrangement=series`:
# dashpot_tuned): s1 kd 5.4977871437821379 N/m, c 395.45355523833092 N s/m;
# s2 kd 54.977871437821379 N/m, c 872.71821059999843 N s/m; s3 kd
# 6.1086523819801532 N/m, c 239.98526408120756 N s/m (the units keep the
# start's kd as s2 and s3 change length). Lateral motion is left undamped,
# as in the report. Representative values, the report gives none: station
# 2.4e+5 kg; elevator 5000 kg, 1 km above the station; upper platform
# 1.0e+4 kg at the top of the 10 km upper tether (s2 + s3); lower tether s1
# 10 km; the lower platform's 10 496.6 kg as in elevator-re-400. Tethers
# Kevlar 29, 1 mm, E = 70 GPa: EA = E pi d^2/4 = 54 977.87 N. The orbit:
# the data base's elevator-orbit (400 km circular, 28.5 deg, J2).
# The crawl: the next report's plan (seed, section 4.0): Swenson's mirror
# image motion control law over a travelled distance of 2 m. The law is
# tetherbench's reconstruction (docs/analytic/elevator-control-laws.md):
# tanh ramps with gamma = 4 over 1/alpha = 400 s, the deceleration the time
# mirror of the acceleration, the ramps covering chi = 0.2 of the distance.
# s2's unstretched length grows by dl(t - 1000 s) over 1.9839013688328051 m, the
# commanded crawl that moves the elevator 2 m from the station in the
# static stretched equilibrium with the units' static deformation T/kd
# (tb_system_crawl_distance_for, GSL's Brent root finder; asserted in
# tests/simulator/test_damper.c, crawl_presolve_includes_the_units; the
# undamped chain's command would travel 2.00077 m here); s3's shrinks by
# as much. The law's duration to within tau = 1e-3 of its end is 3427.34 s,
# so t_F = 4427 s.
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
crawl: {law: mimcl, distance: 1.9839013688328051, alpha_inv: 400, gamma: 4, chi: 0.2, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 11000   # one orbital period (5553.6 s) after the crawl's end and 500 s of settling
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s undamped at the start, 66.0 s with the units
  integrator: auto
  rtol: 1.0e-13   # as elevator-re-400-series-dampers
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: mimcl-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's unstretched length against the MIMCL law's closed form dl'(t - 1000 s): the same formula here, deviation 0 (written with 17 digits; the independent peer 1.8e-16); 1e-9 allows another evaluation of the closed form (rounding ~1e-15); a law 1e-8 too large fails it (any error of chi, gamma or 1/alpha is far larger)"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 1.9e-06
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 3.17e-07; correct simulators reach dirk 1.1e-07, erk 9.9e-08 (rtol 1e-12), dirk 8.8e-08, erk 1e-07 (1e-13), dirk 5.1e-07 and 9.9e-08, erk 1e-07 and 1e-07 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 9.9e-08, 1.3e-07, 1e-07 (1e-11, 1e-12, 1e-13): the estimate + 3 x 5.13e-07"
    control: {kind: amplitude, size: 5.7e-06}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 1.4e-07
    reason: "the elevator's specific force along s3: the reference (bdf, rtol 1.0e-13) has an error estimate of 2.3e-08; correct simulators reach dirk 7.7e-09, erk 7.2e-09 (rtol 1e-12), dirk 6.4e-09, erk 7.3e-09 (1e-13), dirk 3.6e-08 and 7.2e-09, erk 7.4e-09 and 7.3e-09 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 7.2e-09, 9.4e-09, 7.3e-09 (1e-11, 1e-12, 1e-13): the estimate + 3 x 3.63e-08"
    control: {kind: amplitude, size: 4.2e-07}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 5.7e-09
    reason: "s2's tension (the tether's own, EA (l - l0 - z)/l0): the reference (bdf, rtol 1.0e-13) has an error estimate of 9.6e-10; correct simulators reach dirk 3.2e-10, erk 3e-10 (rtol 1e-12), dirk 2.7e-10, erk 3e-10 (1e-13), dirk 1.6e-09 and 3e-10, erk 3.1e-10 and 3e-10 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 3e-10, 4.1e-10, 3e-10 (1e-11, 1e-12, 1e-13): the estimate + 3 x 1.56e-09"
    control: {kind: amplitude, size: 1.7e-08}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 9.2e-09
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 5.86e-09; correct simulators reach dirk 1.1e-09, erk 1.1e-09 (rtol 1e-12), dirk 1.1e-09, erk 1.1e-09 (1e-13), dirk 1.1e-09 and 1.1e-09, erk 1.1e-09 and 1.1e-09 (rtol 1e-12, rows every 2.5 s, 1 s; compared at the reference's rows); the independent peer (bench/peers) 1.1e-09, 1.1e-09, 1.1e-09 (1e-11, 1e-12, 1e-13): the estimate + 3 x 1.1e-09"
    control: {kind: amplitude, size: 2.8e-08}
  - name: travel_after_crawl
    measure: mean-change
    column: s2.length
    window: {from: 4927.3, to: 10480.9}   # one orbital period (5553.6 s) from 500 s after the crawl's end
    expected: 2
    tolerance: 1.0e-2
    reason: "the elevator-station distance's change averaged over one orbital period after the crawl against the 2 m the pre-solved command travels in the static equilibrium with the units: the issue's 1 %; measured 1.98284 m (the independent peer the same, rtol 1e-11 to 1e-13): the librating system's mean lies 1.72 cm below the static value (1.9916 m without the units), as the units double s2's compliance (the ripple: 9.8 cm peak to peak); a travel 1.5 % short fails it (it lies 0.86 % low: 1.5 % long would not)"
    control: {kind: amplitude, size: -1.5e-2}
