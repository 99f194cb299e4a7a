id: libration-coupling
description: out-of-plane start (0.01 rad) driving in-plane libration at second order, equal masses, 1 km
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies:
  - {name: lower, mass: 1000}
  - {name: upper, mass: 1000}
tether:
  - {name: tether, length: 1000, EA: 6.69e+6}
initial:
  out_of_plane: 0.01
run:
  orbits: 5
  dt_out: 10
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: libration-coupling.theta
    tolerance: 1.0e-2
    reason: "the solution is second order in phi0: relative O(phi0^2) = 1e-4, and the in-plane frequency's O(1/K) shift adds phase error over 5 orbits"
    control: {kind: amplitude, size: 3.0e-2}
