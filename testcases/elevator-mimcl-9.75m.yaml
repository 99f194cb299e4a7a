id: elevator-mimcl-9.75m
description: "space elevator: a 9.75 m crawl (travelled), MIMCL law (reconstructed) 1/alpha = 400 s, gamma 4, 80 % at constant speed, after a 1000 s settling lag (t_F = 4427 s), four masses on massless Kevlar tethers"
# The seed report's four-mass elevator model (docs/elevator-scenarios.md),
# as elevator-re-400: lower platform, space station, elevator, upper
# platform on three massless tension-only tethers, undamped. Representative
# values, the report gives none: station 2.4e+5 kg; elevator 5000 kg, 1 km
# above the station; upper platform 1.0e+4 kg at the top of the 10 km upper
# tether (s2 + s3); lower tether s1 10 km; the lower platform's 10 496.6 kg
# puts the system CM at the station in the stretched equilibrium. Tethers
# Kevlar 29, 1 mm, E = 70 GPa: EA = E pi d^2/4 = 54 977.87 N. The orbit:
# the data base's elevator-orbit (400 km circular, 28.5 deg, J2).
# The crawl: the next report's plan (seed, section 4.0): Swenson's mirror
# image motion control law over a travelled distance of 9.75 m. The law is
# tetherbench's reconstruction (docs/analytic/elevator-control-laws.md):
# tanh ramps with gamma = 4 over 1/alpha = 400 s, the deceleration the time
# mirror of the acceleration, the ramps covering chi = 0.2 of the distance.
# s2's unstretched length grows by dl(t - 1000 s) over 9.675204947525188 m, the
# commanded crawl that moves the elevator 9.75 m from the station in the
# static stretched equilibrium (tb_system_crawl_distance_for, GSL's Brent
# root finder; asserted in tests/simulator/test_elevator.c); s3's shrinks by
# as much. The law's duration to within tau = 1e-3 of its end is 3427.34 s,
# so t_F = 4427 s.
orbit: elevator-orbit
system: elevator1   # the data base's four masses on massless tethers s1, s2, s3 (testcases/database.yaml; tetherbench database elevator1)
crawl: {law: mimcl, distance: 9.675204947525188, alpha_inv: 400, gamma: 4, chi: 0.2, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 11000   # one orbital period (5553.6 s) after the crawl's end and 500 s of settling
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s at the start (tb_system_linear_modes, equatorial)
  integrator: auto
  rtol: 1.0e-13   # as the other elevator cases: their histories differ by 5e-7 of their largest between rtol 1e-13 and 1e-12
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: mimcl-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's unstretched length against the MIMCL law's closed form dl'(t - 1000 s): the same formula here, deviation 0 (written with 17 digits); 1e-9 allows another evaluation of the closed form (rounding ~1e-15); a law 1e-8 too large fails it (any error of chi, gamma or 1/alpha is far larger)"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 0.00079
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-13) has an error estimate of 0.000236; correct simulators reach dirk 0.00017, erk 4.3e-05 (rtol 1e-12), dirk 1.3e-05, erk 4.3e-05 (1e-13), 0 and 1.7e-06 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 0.000172"
    control: {kind: amplitude, size: 0.0024}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 5.6e-05
    reason: "the elevator's specific force along s3: the reference (bdf, rtol 1.0e-13) has an error estimate of 1.75e-05; correct simulators reach dirk 1.3e-05, erk 3.2e-06 (rtol 1e-12), dirk 9.3e-07, erk 3.2e-06 (1e-13), 0 and 1.3e-07 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 1.27e-05"
    control: {kind: amplitude, size: 0.00017}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 2.5e-06
    reason: "s2's tension: the reference (bdf, rtol 1.0e-13) has an error estimate of 7.64e-07; correct simulators reach dirk 5.6e-07, erk 1.4e-07 (rtol 1e-12), dirk 4.1e-08, erk 1.4e-07 (1e-13), 0 and 5.5e-09 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 5.56e-07"
    control: {kind: amplitude, size: 7.5e-06}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 4.6e-10
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-13) has an error estimate of 1.66e-10; correct simulators reach dirk 9.8e-11, erk 2.9e-11 (rtol 1e-12), dirk 1.4e-11, erk 3.1e-11 (1e-13), 0 and 1.3e-11 (rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 9.76e-11"
    control: {kind: amplitude, size: 1.4e-09}
  - name: travel_after_crawl
    measure: mean-change
    column: s2.length
    window: {from: 4927.3, to: 10480.9}   # one orbital period (5553.6 s) from 500 s after the crawl's end
    expected: 9.75
    tolerance: 1.0e-2
    reason: "the elevator-station distance's change averaged over one orbital period after the crawl against the 9.75 m the pre-solved command travels in the static equilibrium: the issue's 1 %; the period averages the J2 ripple (5 cm peak to peak), and the mean of the librating system lies 8.4 mm below the static value (9.7416 m measured); a travel 1.5 % long fails it"
    control: {kind: amplitude, size: 1.5e-2}
