id: planar-inclined-spherical
description: planar invariance, 51.6 deg orbit, spherical gravity, five-body 10 km chain librating in plane
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 51.6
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
    reason: "central gravity exerts no force across the orbit plane; what is left is rounding: 6.7e6 m coordinates (ulp 9.3e-10 m) random-walking over ~1e5 steps reach 3e-7 m = 3e-11 L0 in an inertial simulator (measured 1.0e-11 to 1.4e-11)"
    control: {kind: plane-offset, size: 1.0e-8}
