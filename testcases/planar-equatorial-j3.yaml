id: planar-equatorial-j3
description: negative control, J3 breaks the invariance of the equatorial plane (the check needs the out-of-plane motion it predicts)
orbit:
  altitude: 300e3
  inclination_deg: 0
gravity:
  zonal: [J3]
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
  - name: j3_plane_offset
    measure: max-out-of-plane
    column: state
    expected: j3-plane-offset.max
    tolerance: 1e-2
    reason: "first-order estimate 2 a_z / n^2 of the orbit's pull off the equator; neglects O(J3) gradient and O((L/R)^2) terms"
