id: elevator-re-400-aero-thermal
description: "space elevator: elevator-re-400 (a 10 m RE crawl, 1/alpha = 400 s, after a 1000 s lag) with aerodynamic drag in an exponential co-rotating atmosphere and the tethers' thermal model (Sun, cylindrical Earth shadow, Earth infrared and albedo, radiative cooling, thermal strain)"
# The seed report's four-mass elevator model as in elevator-re-400
# (docs/elevator-scenarios.md): lower platform, space station, elevator,
# upper platform on three massless tension-only Kevlar tethers, undamped,
# the same RE crawl. Added: the Working Group's "simple" environment models
# (docs/environment.md).
# Drag: the exponential atmosphere's 400-450 km band of Vallado,
# Fundamentals of Astrodynamics and Applications (4th ed., 2013), Table 8-4
# (from CIRA-72): rho0 = 3.725e-12 kg/m^3 at h0 = 400 km, H = 58.515 km,
# h = |r| - Re; the air co-rotates with the Earth (7.292115e-5 rad/s, IERS).
# Every body's ballistic data are representative (the report gives none):
# cd 2.2 (the free-molecular value of a compact satellite, Montenbruck and
# Gill, Satellite Orbits, sec. 3.5), areas 10, 1000, 20, 10 m^2. The tether:
# Kevlar 29, d = 1 mm, 1440 kg/m^3, cross-flow cd 2.2 on its diameter.
# Thermal: alpha_s 0.6, eps 0.85 (representative of a yellow aramid fibre),
# c 1420 J/(kg K) (DuPont's Kevlar data sheet), axial expansion -2e-6 /K
# (the issue's Kevlar 29), 290 K at t = 0 (the thermal strain's reference);
# solar constant 1361 W/m^2 (Kopp and Lean 2011) over the ephemeris'
# distance squared; Earth infrared 237 W/m^2 at the surface, albedo 0.3,
# both times (Re/r)^2 on the segment's diametral area d l.
# The Sun: the Astronomical Almanac's low-precision formula at the epoch
# 2026-03-20T12:00:00 TT (2.8 h before the March equinox: the Sun at RA
# 359.90 deg, Dec -0.043 deg), the orbit's ascending node at RA 0 at t = 0:
# the orbit nearly contains the Sun; the system starts at the node under the
# Sun and its CM enters the cylindrical shadow (radius Re) at t = 1691.0 s,
# leaves it at 3856.3 s, again 7241.6 s and 9406.9 s: the shadow condition
# r.s < 0 and |r - (r.s) s| < Re on the circle R = Re + 400 km, i = 28.5 deg,
# node fixed at RA 0, argument of latitude n t with the equilibrium's rate
# n = 1.1321800642371338e-3 rad/s (docs/environment.md: the Sun, the
# shadow); J2's nodal regression (-1.43e-6 rad/s) moves them to 1692.9,
# 3860.6, 7249.7, 9417.3 s, and the record's CM crosses at 1692, 3859, 7246
# and 9412 s (rows every 1 s: tests/simulator/test_environment.c). The
# crossing checks' windows are centred on the record's times, +-400 s: a
# few seconds either way leave their measures unchanged
# (docs/elevator-scenarios.md).
orbit: elevator-orbit
environment:
  epoch: 2026-03-20T12:00:00   # TT
  raan_deg: 0                  # the ascending node's right ascension at t = 0
  earth_rate: 7.292115e-5      # rad/s, the atmosphere's rotation (IERS Conventions 2010)
  atmosphere: {model: exponential, density: 3.725e-12, altitude: 400.0e+3, scale_height: 58.515e+3}
  tether: {diameter: 1.0e-3, cd: 2.2, density: 1440}
  thermal: {absorptivity: 0.6, emissivity: 0.85, heat_capacity: 1420, expansion: -2.0e-6, temperature: 290, solar_constant: 1361, earth_ir: 237, albedo: 0.3}
bodies:   # lower end first
  - {name: lower, mass: 10496.6, drag: {cd: 2.2, area: 10}}      # kg: the CM at the station
  - {name: station, mass: 2.4e+5, drag: {cd: 2.2, area: 1000}}   # kg, representative
  - {name: elevator, mass: 5000, drag: {cd: 2.2, area: 20}}      # kg, representative
  - {name: upper, mass: 1.0e+4, drag: {cd: 2.2, area: 10}}       # kg, representative
tether:
  - {name: s1, length: 10.0e+3, EA: 54977.871437821379}  # m, N: lower tether
  - {name: s2, length: 1000, EA: 54977.871437821379}     # station to elevator: lengthens
  - {name: s3, length: 9000, EA: 54977.871437821379}     # elevator to upper platform: shortens
crawl: {law: re, distance: 9.9232863110544312, alpha_inv: 400, gamma: 4, delay: 1000, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 12000
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s, as in elevator-re-400
  integrator: auto
  rtol: 1.0e-14   # the terminators ring the undamped 56 s mode (2e-5 m/s^2 a crossing) and its phase error grows over the run: the elevator's acceleration differs by 1.1e-5 of its largest between rtol 1e-13 and 1e-12, 1.7e-6 between 1e-14 and 1e-13
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: re-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's unstretched length against the RE law's closed form dl'(t - 1000 s), as in elevator-re-400 (the thermal strain is not in l0_rate); a law 1e-8 too large fails it"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 1.6e-4
    reason: "the station's radial specific force (tethers and drag): the reference (bdf, rtol 1.0e-14) has an error estimate of 1.12e-05; correct simulators reach dirk 4.8e-05, erk 4.6e-06 (rtol 1e-12), dirk 7.7e-06, erk 4.7e-06 (1e-13), at the case's 5 s rows; rows every 2.5 s and 1 s (bdf, 1e-14), compared at the reference's rows: 9.1e-07 and 1.2e-06: the estimate + 3 x 4.77e-05"
    control: {kind: amplitude, size: 4.8e-4}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 2.4e-5
    reason: "the elevator's specific force along s3 (tethers and drag): the reference (bdf, rtol 1.0e-14) has an error estimate of 1.69e-06; correct simulators reach dirk 7.3e-06, erk 7e-07 (rtol 1e-12), dirk 1.2e-06, erk 7.1e-07 (1e-13), at the case's 5 s rows; rows every 2.5 s and 1 s (bdf, 1e-14), compared at the reference's rows: 1.4e-07 and 1.8e-07: the estimate + 3 x 7.27e-06"
    control: {kind: amplitude, size: 7.2e-5}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 1.1e-6
    reason: "s2's tension (the thermal strain in it): the reference (bdf, rtol 1.0e-14) has an error estimate of 7.34e-08; correct simulators reach dirk 3.2e-07, erk 3e-08 (rtol 1e-12), dirk 5.1e-08, erk 3.1e-08 (1e-13), at the case's 5 s rows; rows every 2.5 s and 1 s (bdf, 1e-14), compared at the reference's rows: 6e-09 and 7.8e-09: the estimate + 3 x 3.16e-07"
    control: {kind: amplitude, size: 3.3e-6}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 1.4e-9
    reason: "the line's in-plane angle (differential drag tilts it): the reference (bdf, rtol 1.0e-14) has an error estimate of 1.84e-10; correct simulators reach dirk 3.9e-10, erk 1.1e-10 (rtol 1e-12), dirk 5.6e-11, erk 5e-11 (1e-13), at the case's 5 s rows; rows every 2.5 s and 1 s (bdf, 1e-14), compared at the reference's rows: 2.9e-11 and 1.9e-11: the estimate + 3 x 3.86e-10"
    control: {kind: amplitude, size: 4.2e-9}
  - name: s2_temperature_history
    measure: max-deviation
    column: s2.temperature
    expected: reference
    tolerance: 6.8e-9
    reason: "s2's temperature: the reference (bdf, rtol 1.0e-14) has an error estimate of 2.55e-11; correct simulators reach dirk 3.6e-10, erk 2.2e-09 (rtol 1e-12), dirk 3.6e-11, erk 5.1e-11 (1e-13), at the case's 5 s rows; rows every 2.5 s and 1 s (bdf, 1e-14), compared at the reference's rows: 8.3e-13 and 7.6e-13: the estimate + 3 x 2.23e-09"
    control: {kind: amplitude, size: 2.1e-8}
  - name: s2_length_history
    measure: max-deviation
    column: s2.length
    expected: reference
    tolerance: 7.6e-9
    reason: "s2's actual length (its thermal strain: 0.18 m between shadow and sunlight): the reference (bdf, rtol 1.0e-14) has an error estimate of 5.43e-10; correct simulators reach dirk 2.3e-09, erk 2.2e-10 (rtol 1e-12), dirk 3.8e-10, erk 2.3e-10 (1e-13), at the case's 5 s rows; rows every 2.5 s and 1 s (bdf, 1e-14), compared at the reference's rows: 4.4e-11 and 5.7e-11: the estimate + 3 x 2.34e-09"
    control: {kind: amplitude, size: 2.3e-8}
  - name: terminator_kick_1
    measure: band-jump
    column: elevator.f_along
    window: {from: 1292, to: 2092}   # the crossing at 1692 s (into the shadow, during the crawl) in the middle
    band: {from: 50, to: 62}   # s: the longitudinal mode of the elevator between s2 and s3 (56.2 s)
    expected: zero
    tolerance: 5.0e-6
    bound: lower
    reason: "the kick the terminator gives the undamped 56 s mode (m/s^2: its phasor's change across the crossing): the Sun's heating of every segment starts or stops at once (0.51 K/s: alpha_s S / (c rho_t pi d/4)), so each strain rate jumps; measured 1.95e-5 (dirk, erk alike); windows without a crossing 4.4e-8 to 3.0e-7, elevator-re-400 without the thermal model 1.1e-9: 5e-6 is a quarter of the kick, 17 times the largest quiet figure; a kick a fifth as large fails it"
    control: {kind: amplitude, size: -0.8}
  - name: terminator_kick_2
    measure: band-jump
    column: elevator.f_along
    window: {from: 3459, to: 4259}   # the crossing at 3859 s (out of it, during the crawl) in the middle
    band: {from: 50, to: 62}   # s: the longitudinal mode of the elevator between s2 and s3 (56.2 s)
    expected: zero
    tolerance: 5.0e-6
    bound: lower
    reason: "the kick the terminator gives the undamped 56 s mode (m/s^2: its phasor's change across the crossing): the Sun's heating of every segment starts or stops at once (0.51 K/s: alpha_s S / (c rho_t pi d/4)), so each strain rate jumps; measured 1.96e-5 (dirk, erk alike); windows without a crossing 4.4e-8 to 3.0e-7, elevator-re-400 without the thermal model 1.0e-10: 5e-6 is a quarter of the kick, 17 times the largest quiet figure; a kick a fifth as large fails it"
    control: {kind: amplitude, size: -0.8}
  - name: terminator_kick_3
    measure: band-jump
    column: elevator.f_along
    window: {from: 6846, to: 7646}   # the crossing at 7246 s (into it, after the crawl) in the middle
    band: {from: 50, to: 62}   # s: the longitudinal mode of the elevator between s2 and s3 (56.2 s)
    expected: zero
    tolerance: 5.0e-6
    bound: lower
    reason: "the kick the terminator gives the undamped 56 s mode (m/s^2: its phasor's change across the crossing): the Sun's heating of every segment starts or stops at once (0.51 K/s: alpha_s S / (c rho_t pi d/4)), so each strain rate jumps; measured 1.94e-5 (dirk, erk alike); windows without a crossing 4.4e-8 to 3.0e-7, elevator-re-400 without the thermal model 2.2e-10: 5e-6 is a quarter of the kick, 17 times the largest quiet figure; a kick a fifth as large fails it"
    control: {kind: amplitude, size: -0.8}
  - name: terminator_kick_4
    measure: band-jump
    column: elevator.f_along
    window: {from: 9012, to: 9812}   # the crossing at 9412 s (out of it) in the middle
    band: {from: 50, to: 62}   # s: the longitudinal mode of the elevator between s2 and s3 (56.2 s)
    expected: zero
    tolerance: 5.0e-6
    bound: lower
    reason: "the kick the terminator gives the undamped 56 s mode (m/s^2: its phasor's change across the crossing): the Sun's heating of every segment starts or stops at once (0.51 K/s: alpha_s S / (c rho_t pi d/4)), so each strain rate jumps; measured 1.97e-5 (dirk, erk alike); windows without a crossing 4.4e-8 to 3.0e-7, elevator-re-400 without the thermal model 1.3e-10: 5e-6 is a quarter of the kick, 17 times the largest quiet figure; a kick a fifth as large fails it"
    control: {kind: amplitude, size: -0.8}
  - name: no_kick_without_crossing
    measure: band-jump
    column: elevator.f_along
    window: {from: 5600, to: 6400}   # after the crawl, 2141 s from the last crossing and 846 s before the next
    band: {from: 50, to: 62}   # s: the longitudinal mode (56.2 s)
    expected: zero
    tolerance: 5.0e-6
    reason: "the same phasor change across a window's middle with no crossing (m/s^2): the ringing goes on unchanged (measured 1.49e-7, dirk and erk alike; other quiet windows 4.4e-8 to 3.0e-7, below the kicks' 1.94e-5 by 65 times or more), so the kicks are the crossings' and not any window's; the bound of the kicks' checks, 5e-6, 34 times this; a kick of 5.2e-6 here fails it"
    control: {kind: amplitude, size: 34}
  - name: thermal_length_sign
    measure: slope
    column: s2.length
    against: s2.temperature
    window: {from: 5317.4, to: 12000}   # after the crawl (t_F): sunlit, the shadow from 7246 to 9412 s, sunlit
    # At a constant tension T = EA ((l - l0)/l0 - alpha_T (T_s - T0)) gives
    # dl/dT_s = l0 alpha_T: l0 = 1000 + 9.9232863110544312 m after the crawl,
    # alpha_T = -2e-6 /K
    expected: -2.0198465726221088e-3
    tolerance: 0.5
    # The tension is not constant (404.9 to 409.5 N, 8 cm of stretch: the
    # J2-driven libration) nor is the J2 ripple of the length (5 cm); both
    # follow the orbit as the temperature does, so they bias the slope: 13 %
    # over this window, 15 to 24 % over others after the crawl.
    reason: "s2's actual length against its temperature (m/K, least squares): heated it shortens, as the negative coefficient says; measured -1.755e-3 (dirk, erk alike), 13 % short of l0 alpha_T, the tension's and the J2 ripple's share (comment); 0.5 keeps the sign and a factor 2: the opposite coefficient is 2.0 off, no thermal strain 1.0; a record with 0.4 of this slope fails it"
    control: {kind: amplitude, size: -0.6}
