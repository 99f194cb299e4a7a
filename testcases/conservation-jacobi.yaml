id: conservation-jacobi
description: Jacobi integral in the frame turning with the circular orbit, spherical gravity, undamped three-body 10 km chain
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: middle, mass: 50}
  - {name: subsatellite, mass: 500}
tether:
  - {name: s1, length: 5000, EA: 6.0e+4}
  - {name: s2, length: 5000, EA: 6.0e+4}
initial:
  in_plane_deg: 10
  out_of_plane_deg: 5
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: jacobi
    measure: jacobi-drift
    column: state
    expected: zero
    tolerance: 1.0e-10
    reason: "J = E - n z.H is exact in central gravity; correct simulators reach 3.4e-12 (this suite) and 2.4e-12 (inertial DOP853, rtol 1.0e-12); a 1.0e-6 error of the relative velocities gives 1e-7"
    control: {kind: velocity-drift, size: 1.0e-6}
