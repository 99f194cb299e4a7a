id: conservation-jacobi
description: Jacobi integral in the frame turning with the circular orbit, spherical gravity, undamped three-body 10 km chain
orbit:
  altitude: 300e3
  inclination_deg: 28.5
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
  - name: jacobi
    measure: jacobi-drift
    column: state
    expected: zero
    tolerance: 1e-10
    reason: "central gravity in a frame turning uniformly: J = E - n z.H is exact; it drifts only by integration error (rtol 1e-12)"
