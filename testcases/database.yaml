# The data base: the standard orbits and systems of the 1987 Tether
# Applications Simulation Working Group's standard cases (a TSS-1-like
# system and its orbit), by name. Not a case: cases refer to an entry with
# `orbit: NAME` (gravity and orbit) and `system: NAME` (bodies and tether),
# and may override single values (docs/cases.md, "The data base").
# `tetherbench database [NAME]` prints every entry with its derived
# quantities. SI units; the case files' rules (numbers both YAML 1.1 and
# 1.2 read as numbers, each key once).
orbits:
  - name: tss1-orbit
    description: "the TSS-1-like system's orbit: circular, 300 km, 28.5 deg, Earth with J2"
    source: "altitude 300 km circular and inclination 28.5 deg: the Working Group's TSS-1-like data base (design brief, DESIGN.md section 5; 28.5 deg is the latitude of the Shuttle's launch site, its due-east inclination); mu, Re: WGS 84 (GM, semi-major axis); J2: EGM96/JGM-3 (physics/tb_physics.h TB_EARTH_J2); the values testcases/wg1-out-of-plane.yaml and libration-*-tss.yaml write out (the libration cases without J2)"
    gravity:
      mu: 3.986004418e+14   # m^3/s^2, WGS 84 GM (TB_EARTH_MU)
      Re: 6378137.0         # m, WGS 84 equatorial radius, reference radius of J2 (TB_EARTH_RADIUS)
      J2: 1.08262668e-3     # EGM96/JGM-3 (TB_EARTH_J2); J3, J4 off (wg1-out-of-plane has J2 only)
    orbit:
      altitude: 300.0e+3    # m above Re: DESIGN.md section 5 (~300 km)
      eccentricity: 0       # circular: DESIGN.md section 5
      inclination_deg: 28.5 # DESIGN.md section 5
  - name: elevator-orbit
    description: "the space elevator scenarios' orbit: circular, 400 km, 28.5 deg, Earth with J2"
    source: "representative values (the seed report gives no orbit for its elevator runs): a space station's altitude of about 400 km, circular, at the Shuttle's due-east inclination 28.5 deg as the TSS-1-like orbit; mu, Re: WGS 84; J2: EGM96/JGM-3 (physics/tb_physics.h), J3, J4 off; docs/elevator-scenarios.md"
    gravity:
      mu: 3.986004418e+14   # m^3/s^2, WGS 84 GM (TB_EARTH_MU)
      Re: 6378137.0         # m, WGS 84 equatorial radius (TB_EARTH_RADIUS)
      J2: 1.08262668e-3     # EGM96/JGM-3 (TB_EARTH_J2); J3, J4 off
    orbit:
      altitude: 400.0e+3    # m above Re: a space station's (representative)
      eccentricity: 0       # circular
      inclination_deg: 28.5 # as tss1-orbit
systems:
  - name: tss1
    description: "TSS-1-like: orbiter 1.0e+5 kg below, subsatellite 500 kg above, 20 km tether of 2.54 mm, EA 6.0e+4 N, 146 kg"
    source: "masses, tether length and diameter: DESIGN.md section 5 (orbiter ~1e5 kg, subsatellite ~500 kg, 20 km, 2.54 mm); EA 6.0e+4 N: testcases/libration-in-tss.yaml and libration-out-tss.yaml (an effective modulus of about 1.2e+10 Pa over 5.07e-6 m^2); tether mass 146 kg (7.3e-3 kg/m, 2.54 mm Kevlar, material density 1441 kg/m^3): bench/bench_beads.c, tests/simulator/test_run.c; damping 0: a choice (the Working Group's cases and the conservation checks are undamped; a case overrides it)"
    orbit: tss1-orbit       # the orbit it flies on, for its derived quantities
    bodies:                 # lower end first
      - {name: orbiter, mass: 1.0e+5}       # kg, the Shuttle orbiter: DESIGN.md section 5
      - {name: subsatellite, mass: 500}     # kg, the TSS-1 satellite: DESIGN.md section 5
    tether:
      name: tether
      length: 20.0e+3       # m, unstretched: DESIGN.md section 5
      diameter: 2.54e-3     # m: DESIGN.md section 5; area 5.067e-6 m^2
      EA: 6.0e+4            # N: testcases/libration-*-tss.yaml (effective modulus 1.18e+10 Pa)
      mass: 146             # kg, 7.3e-3 kg/m over 20 km: bench/bench_beads.c
      damping: 0            # N s, Kelvin-Voigt: a choice (undamped, as the standard cases)
  - name: elevator1
    description: "the space elevator scenarios' four-mass system: lower platform, space station 2.4e+5 kg, elevator 5000 kg 1 km above it, upper platform 1.0e+4 kg, on three massless Kevlar 29 tethers of 1 mm (10 km below the station, 1 km + 9 km above)"
    source: "representative values (the seed report, SAO Quarterly Report #9, 1987, gives no numbers for its elevator system; DESIGN.md section 6): the masses and lengths are choices; the lower platform's 10496.6 kg puts the system CM at the station in the stretched equilibrium (GSL's Brent root finder on the simulator's relative equilibrium, tests/simulator/test_elevator.c, to 0.1 kg); Kevlar 29: diameter 1 mm, density 1440 kg/m^3, E = 70 GPa, so EA = E pi d^2/4 = 54977.871437821379 N; the segments are massless (the report's four-mass model; the material's 1.13e-3 kg/m is 11.3 kg over 10 km); undamped; docs/elevator-scenarios.md"
    orbit: elevator-orbit
    bodies:                 # lower end first
      - {name: lower, mass: 10496.6}      # kg: the CM at the station (above)
      - {name: station, mass: 2.4e+5}     # kg, representative
      - {name: elevator, mass: 5000}      # kg, representative
      - {name: upper, mass: 1.0e+4}       # kg, representative
    tether:                 # one segment between each two bodies, lower end first
      - {name: s1, length: 10.0e+3, diameter: 1.0e-3, EA: 54977.871437821379}  # m, m, N: lower tether
      - {name: s2, length: 1000, diameter: 1.0e-3, EA: 54977.871437821379}     # station to elevator: a crawl lengthens it
      - {name: s3, length: 9000, diameter: 1.0e-3, EA: 54977.871437821379}     # elevator to upper platform: a crawl shortens it
