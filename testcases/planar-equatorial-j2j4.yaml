id: planar-equatorial-j2j4
description: planar invariance, equatorial orbit, J2 + J4, five-body 10 km chain librating in plane
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
  J2: 1.08262668e-3
  J4: -1.61962159e-6
orbit:
  altitude: 300.0e+3
  inclination_deg: 0
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: b1, mass: 20}
  - {name: b2, mass: 20}
  - {name: b3, mass: 20}
  - {name: subsatellite, mass: 500}
tether:
  - {name: s1, length: 2500, EA: 6.0e+4}
  - {name: s2, length: 2500, EA: 6.0e+4}
  - {name: s3, length: 2500, EA: 6.0e+4}
  - {name: s4, length: 2500, EA: 6.0e+4}
initial:
  in_plane_deg: 5
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  rtol: 1.0e-10
checks:
  - name: max_out_of_plane
    measure: max-out-of-plane
    column: state
    expected: zero
    tolerance: 1.0e-9
    reason: "even zonal terms exert no force across the equatorial plane; what is left is rounding: 6.7e6 m coordinates (ulp 9.3e-10 m) random-walking over ~1e5 steps reach 3e-7 m = 3e-11 L0 in an inertial simulator"
    control: {kind: plane-offset, size: 1.0e-8}
