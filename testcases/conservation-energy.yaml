id: conservation-energy
description: energy and axial angular momentum, J2, 51.6 deg, undamped three-body 10 km chain librating in and out of plane
orbit:
  altitude: 300e3
  inclination_deg: 51.6
gravity:
  zonal: [J2]
bodies:
  - {name: orbiter, mass: 1e5}
  - {name: middle, mass: 50}
  - {name: subsatellite, mass: 500}
tether:
  - {name: s1, length: 5000, EA: 6.0e4}
  - {name: s2, length: 5000, EA: 6.0e4}
initial:
  in_plane_deg: 10
  out_of_plane_deg: 5
run:
  orbits: 10
  dt_out: 20
  integrator: bdf
  rtol: 1e-12
checks:
  - name: energy
    measure: energy-drift
    column: state
    expected: zero
    tolerance: 1e-10
    reason: "J2 is conservative and time-independent in the inertial frame: E drifts only by integration error (rtol 1e-12)"
  - name: axial_momentum
    measure: axial-momentum-drift
    column: state
    expected: zero
    tolerance: 1e-10
    reason: "zonal gravity is symmetric about the axis: Hz drifts only by integration error (rtol 1e-12)"
