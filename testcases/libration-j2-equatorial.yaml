id: libration-j2-equatorial
description: libration in and out of plane in an equatorial circular orbit with J2, equal masses, 1 km
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
  J2: 1.08262668e-3
orbit:
  altitude: 300.0e+3
  inclination_deg: 0
bodies:
  - {name: lower, mass: 1000}
  - {name: upper, mass: 1000}
tether:
  - {name: tether, length: 1000, EA: 6.69e+6}
initial:
  in_plane_deg: 0.01
  out_of_plane_deg: 0.01
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: omega_in
    measure: frequency
    column: line.theta
    expected: j2-libration.omega_in
    tolerance: 1.0e-6
    reason: "the J2 solution is for a rigid dumbbell: elasticity (2/K = 2e-7) and O((L/R)^2) = 2e-8 are neglected"
    control: {kind: frequency, size: 3.0e-6}
  - name: omega_out
    measure: frequency
    column: line.phi
    expected: j2-libration.omega_out
    tolerance: 1.0e-6
    reason: "O((L/R)^2) = 2e-8 and O(eps^2) = 1e-6 relative to the J2 shift are neglected"
    control: {kind: frequency, size: 3.0e-6}
