id: planar-equatorial-j2j4
description: planar invariance, equatorial orbit, J2 + J4, five-body 10 km chain librating in plane
orbit:
  altitude: 300e3
  inclination_deg: 0
gravity:
  zonal: [J2, J4]
bodies:
  - {name: orbiter, mass: 1e5}
  - {name: b1, mass: 20}
  - {name: b2, mass: 20}
  - {name: b3, mass: 20}
  - {name: subsatellite, mass: 500}
tether:
  - {name: s1, length: 2500, EA: 6.0e4}
  - {name: s2, length: 2500, EA: 6.0e4}
  - {name: s3, length: 2500, EA: 6.0e4}
  - {name: s4, length: 2500, EA: 6.0e4}
initial:
  in_plane_deg: 5
run:
  orbits: 10
  dt_out: 20
  integrator: bdf
  rtol: 1e-10
checks:
  - name: max_out_of_plane
    measure: max-out-of-plane
    column: state
    expected: zero
    tolerance: 1e-12
    reason: "even zonal terms exert no force across the equatorial plane: anything above round-off is a bug"
