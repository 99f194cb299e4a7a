id: elevator-balanced-100
description: "space elevator: a 10 m crawl, RE law 1/alpha = 100 s, Dt = 500 s, gamma 4, tether 1 balancing it, after a 1000 s settling lag (t_F = 2329 s), four masses on massless Kevlar tethers"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md):
# lower platform, space station, elevator, upper platform on three massless
# tension-only tethers, undamped (elevator-re-100 has the report's series
# dampers; this case keeps the undamped system its balance was measured
# on). Representative values, the report gives none: station
# 2.4e+5 kg; elevator 5000 kg, 1 km above the station; upper platform
# 1.0e+4 kg at the top of the 10 km upper tether (s2 + s3); lower tether s1
# 10 km; the lower platform's 10 496.6 kg puts the system CM at the station
# in the stretched equilibrium (solved with GSL's Brent root finder:
# tests/simulator/test_elevator.c). Tethers Kevlar 29, 1 mm, E = 70 GPa:
# EA = E pi d^2/4 = 54 977.87 N. The orbit: the data base's elevator-orbit
# (400 km circular, 28.5 deg, J2).
# The crawl: s2's unstretched length grows by dl(t - 1000 s) of the RE law
# (10 m, 1/alpha = 100 s, gamma = 4, Dt = 500 s), s3's shrinks by as much;
# the law's duration to within tau = 1e-3 of the end is t_c, so t_F = 1000 s
# + t_c = 2329 s (the report's Fig.: DESIGN.md section 6).
# Tether 1 balances the crawl (balances: s1): its unstretched length grows
# by m_elevator / m_lower dl = 0.476 dl, a feedforward that keeps the CM at
# the station (the station ends 1.2 cm from it, not 0.19 m as in
# elevator-re-100): the issue's CM control, open loop.
orbit: elevator-orbit
system: elevator1   # the data base's four masses on massless tethers s1, s2, s3 (testcases/database.yaml; tetherbench database elevator1)
crawl: {law: re, distance: 10, alpha_inv: 100, gamma: 4, delay: 500, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3, balances: s1}
run:
  t_end: 10000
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
  - name: station_x_history
    measure: max-deviation
    column: station.x
    expected: reference
    tolerance: 1.1e-05
    reason: "the station's radial offset from the CM: the reference (bdf, rtol 1.0e-13) has an error estimate of 8.13e-06; correct simulators reach dirk 6e-07, erk 8.2e-07 (rtol 1e-12), dirk 7.4e-07, erk 8.2e-07 (1e-13), 3.7e-07 and 1.2e-07 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 8.18e-07"
    control: {kind: amplitude, size: 3.3e-05}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 7.4e-06
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 5.64e-06; correct simulators reach dirk 4.3e-07, erk 5.7e-07 (rtol 1e-12), dirk 5.2e-07, erk 5.7e-07 (1e-13), 2.7e-07 and 9.9e-08 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3.1 x 5.69e-07 (the rule's 3 x would give 7.3e-06; not loosened)"
    control: {kind: amplitude, size: 2.2e-05}
  - name: s1_tension_history
    measure: max-deviation
    column: s1.tension
    expected: reference
    tolerance: 4.5e-08
    reason: "s1's tension: the reference (bdf, rtol 1.0e-13) has an error estimate of 3.43e-08; correct simulators reach dirk 2.5e-09, erk 3.5e-09 (rtol 1e-12), dirk 3.1e-09, erk 3.5e-09 (1e-13), 1.6e-09 and 5.1e-10 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 3.46e-09"
    control: {kind: amplitude, size: 1.4e-07}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 1.5e-08
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 1.14e-08; correct simulators reach dirk 8.5e-10, erk 1e-09 (rtol 1e-12), dirk 9.4e-10, erk 1e-09 (1e-13), 7.2e-10 and 4.5e-10 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 1e-09"
    control: {kind: amplitude, size: 4.5e-08}
  - name: cm_held
    measure: max-change
    column: station.x
    expected: zero
    tolerance: 0.02
    reason: "the station's largest radial departure from where it started relative to the system CM (m), at most 2 cm: tether 1's feed-forward lowers the lower platform as the elevator climbs, and the station stays within 1.21 cm (measured); without it the station drifts 0.19 m (elevator-re-100: 5000 kg x 10 m / 2.6e+5 kg); a station that drifts twice as far fails it"
    control: {kind: amplitude, size: 1.0}
