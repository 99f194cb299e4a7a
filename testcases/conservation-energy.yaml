id: conservation-energy
description: energy and axial angular momentum, J2, 51.6 deg, undamped three-body 10 km chain librating in and out of plane
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
  J2: 1.08262668e-3
orbit:
  altitude: 300.0e+3
  inclination_deg: 51.6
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
  dt_out: 5   # the tethers ring at ~40 s: the energy balance integrates the tidal work over it
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: energy
    measure: energy-drift
    column: state
    expected: zero
    tolerance: 1.0e-8
    reason: "the balance of E (docs/analytic/conservation.md) holds exactly; correct simulators reach 7.2e-10 (this suite: relative positions carry 1e-10 m once its reference orbit is 300 km behind) and 1.1e-10 (inertial DOP853, rtol 1.0e-12); a 1.0e-6 error of the relative velocities gives 1e-6"
    control: {kind: velocity-drift, size: 1.0e-6}
  - name: axial_momentum
    measure: axial-momentum-drift
    column: state
    expected: zero
    tolerance: 1.0e-8
    reason: "zonal gravity exerts no torque about the axis; correct simulators reach 2.4e-10 (this suite) and 3.8e-12 (inertial DOP853); a 1.0e-6 error of the relative velocities gives 1e-6"
    control: {kind: velocity-drift, size: 1.0e-6}
