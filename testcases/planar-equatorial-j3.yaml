id: planar-equatorial-j3
description: negative control, J3 breaks the invariance of the equatorial plane (the check needs the out-of-plane motion it predicts)
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
  J3: -2.53265649e-6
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
  - name: j3_plane_offset
    measure: max-out-of-plane
    column: state
    expected: j3-plane-offset.max
    tolerance: 1.0e-2
    reason: "first-order estimate 2 a_z / n^2 = 3 |J3| R (Re/R)^3 of the orbit's pull off the equator (4.4e-3 L0); neglects O(J3) gradient and O((L/R)^2) terms (1.6e-3 measured)"
    control: {kind: plane-offset, size: 2.0e-3}
