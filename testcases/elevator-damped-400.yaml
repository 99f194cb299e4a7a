id: elevator-damped-400
description: "space elevator: elevator-re-400 with a longitudinal damper on every segment (a spring of the segment's stiffness in series with the dashpot tuned to its two-body mode): the same 10 m crawl, its ringing damped"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md):
# lower platform, space station, elevator, upper platform on three massless
# tension-only tethers, each with the report's longitudinal damper
# (docs/analytic/longitudinal-damper.md): a spring kd = EA/l0 (the segment's
# stiffness at the start) in series with the dashpot tuned to the segment's
# two-body mode (reduced mass m_r of its end bodies, omega0 = sqrt(kd/m_r)):
# c = 2^(-3/4) kd/omega0 (`tetherbench analytic damper-dumbbell m1=.. m2=..
# EA=.. length=.. damper_stiffness=..`: dashpot_tuned), damping ratio 0.2071
# for that mode alone: s1 kd 5.4977871437821379 N/m, m_r 10 056.75 kg,
# c 139.81394527667638 N s/m; s2 kd 54.977871437821379 N/m, m_r 4 897.96 kg,
# c 308.55248239012417 N s/m; s3 kd 6.1086523819801532 N/m, m_r 3 333.33 kg,
# c 84.84760380833316 N s/m. The undamped elevator-re-400's record fails
# every history check here (station 2.1e-3, elevator 9.6e-6, s2 tension
# 7.3e-6, theta 2.4e-3 against tolerances of 4.5e-8, 2.8e-9, 1.6e-10,
# 1.5e-8): the dampers
# are in what is checked. Representative values, the report gives none: station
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
bodies:   # lower end first
  - {name: lower, mass: 10496.6}      # kg: the CM at the station (above)
  - {name: station, mass: 2.4e+5}     # kg, representative
  - {name: elevator, mass: 5000}      # kg, representative
  - {name: upper, mass: 1.0e+4}       # kg, representative
tether:
  - {name: s1, length: 10.0e+3, EA: 54977.871437821379, damper: {stiffness: 5.4977871437821379, dashpot: 139.81394527667638}}  # lower tether
  - {name: s2, length: 1000, EA: 54977.871437821379, damper: {stiffness: 54.977871437821379, dashpot: 308.55248239012417}}     # station to elevator: lengthens
  - {name: s3, length: 9000, EA: 54977.871437821379, damper: {stiffness: 6.1086523819801532, dashpot: 84.84760380833316}}      # elevator to upper platform: shortens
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
    tolerance: 4.5e-08
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 2.02e-08; correct simulators reach dirk 8.7e-09, erk 3.6e-09 (rtol 1e-12), dirk 8e-09, erk 4e-09 (1e-13), 3.3e-09 and 3.8e-09 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 2.8 x 8.7e-09 (the rule's 3 x would give 4.6e-08; not loosened)"
    control: {kind: amplitude, size: 1.4e-07}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 2.8e-09
    reason: "the elevator's specific force along s3: the reference (bdf, rtol 1.0e-13) has an error estimate of 1.33e-09; correct simulators reach dirk 4.9e-10, erk 2.3e-10 (rtol 1e-12), dirk 4.8e-10, erk 2.3e-10 (1e-13), 2.2e-10 and 2.4e-10 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 4.93e-10"
    control: {kind: amplitude, size: 8.4e-09}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 1.6e-10
    reason: "s2's tension (the damper's force included): the reference (bdf, rtol 1.0e-13) has an error estimate of 7.78e-11; correct simulators reach dirk 2.6e-11, erk 1.4e-11 (rtol 1e-12), dirk 2.7e-11, erk 1.3e-11 (1e-13), 7.8e-12 and 1.3e-11 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 2.66e-11"
    control: {kind: amplitude, size: 4.8e-10}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 1.5e-08
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 8.37e-09; correct simulators reach dirk 2e-09, erk 1.9e-09 (rtol 1e-12), dirk 2e-09, erk 1.9e-09 (1e-13), 1.6e-11 and 1.2e-09 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 1.96e-09"
    control: {kind: amplitude, size: 4.5e-08}
