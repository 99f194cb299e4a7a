id: elevator-harris-priester
description: "space elevator at rest, one orbit, drag in the Harris-Priester atmosphere (its day-night bulge, n = 2), four masses on massless Kevlar tethers: the station's drag at the start against the model's closed form and its swing over the orbit"
# The seed report's four-mass elevator model as in elevator-re-400
# (docs/elevator-scenarios.md), no crawl, no thermal model: drag only, in
# the Working Group's "complex" atmosphere, Harris-Priester
# (docs/environment.md: Montenbruck and Gill, Satellite Orbits, 2000,
# section 3.5.2, table 3.8, mean solar activity; cos^n(psi/2) with n = 2,
# their value for low inclinations; the bulge's apex 30 deg east of the
# Sun), co-rotating with the Earth (7.292115e-5 rad/s). Ballistic data as
# in elevator-re-400-aero-thermal (cd 2.2; 10, 1000, 20, 10 m^2; the
# tether's cross-flow cd 2.2 on 1 mm). The Sun: the Almanac's formula at
# the epoch 2026-03-20T12:00:00 TT, RA 359.8998 deg, Dec -0.0434 deg, the
# node at RA 0: the orbit nearly holds the Sun, so the station passes near
# the bulge's apex (30 deg after the node) and its antipode every orbit.
orbit: elevator-orbit
environment:
  epoch: 2026-03-20T12:00:00   # TT
  raan_deg: 0                  # the ascending node's right ascension at t = 0
  earth_rate: 7.292115e-5      # rad/s, the atmosphere's rotation (IERS Conventions 2010)
  atmosphere: {model: harris-priester, exponent: 2}
  tether: {diameter: 1.0e-3, cd: 2.2, density: 1440}
bodies:   # lower end first
  - {name: lower, mass: 10496.6, drag: {cd: 2.2, area: 10}}      # kg: the CM at the station
  - {name: station, mass: 2.4e+5, drag: {cd: 2.2, area: 1000}}   # kg, representative
  - {name: elevator, mass: 5000, drag: {cd: 2.2, area: 20}}      # kg, representative
  - {name: upper, mass: 1.0e+4, drag: {cd: 2.2, area: 10}}       # kg, representative
tether:
  - {name: s1, length: 10.0e+3, EA: 54977.871437821379}  # m, N: lower tether
  - {name: s2, length: 1000, EA: 54977.871437821379}     # station to elevator
  - {name: s3, length: 9000, EA: 54977.871437821379}     # elevator to upper platform
run:
  orbits: 1     # the Kepler period, 5553.6 s: the station passes the bulge's apex and its antipode once
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s, as in elevator-re-400
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: drag_at_start
    measure: mean
    column: station.drag
    window: {from: 0, to: 5}   # the first two rows
    # 1/2 rho cd A |v - omega_E p x r|^2 at t = 0: the station at the node,
    # r = R + x_s on the x axis (R = Re + 400 km, x_s = -1.6404667767e-3 m
    # from the CM), v = n r along (0, cos i, sin i) with the equilibrium's
    # n = 1.1321800642371338e-3 rad/s, the air omega_E r along y: |v_rel|^2
    # = 5.246886519e7 m^2/s^2; rho from table 3.8 at h = 399.999998 km (the
    # 380 to 400 km interval: rho_m 2.249e-12, rho_M 7.492e-12 kg/m^3) and
    # the Sun at RA 359.899770 deg, Dec -0.043446 deg: cos^2(psi/2) = (1 +
    # cos(dec) cos(ra + 30 deg))/2 = 0.93344925, rho = 7.143074586e-12
    expected: 0.41226791926331419
    tolerance: 2.0e-3
    reason: "the station's drag at the start against Harris-Priester's closed form (N; the comment's values, an independent evaluation agrees with the record's first row to 4e-16): the mean of the first two rows is 4.5e-4 above it (the station moves 0.32 deg towards the bulge's apex in 5 s); 2e-3 is 4 times that; the exponential model gives 0.215 N (-48 %), a bulge without its 30 deg lag +4.9 %, n = 6 instead of 2 -8.8 %; a drag 0.5 % high fails it"
    control: {kind: amplitude, size: 5.0e-3}
  - name: bulge_swing
    measure: max-change
    column: station.drag
    expected: zero
    tolerance: 0.1
    bound: lower
    reason: "the station's drag over the orbit (N, the largest change from the start): with the Sun near the orbit plane the station passes near the bulge's apex and its antipode, where rho_M/rho_m = 3.33 at 400 km; measured 0.2845 N (0.4278 to 0.1278 N); the exponential model, which has no bulge, swings by 0.011 N (its altitude and the air's relative speed alone), far below 0.1 N; a record with 4 % of this swing (the exponential model's) fails it"
    control: {kind: amplitude, size: -0.96}
