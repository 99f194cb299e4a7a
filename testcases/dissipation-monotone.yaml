id: dissipation-monotone
description: Kelvin-Voigt damping of the longitudinal mode, 2 x 500 kg on a 20 km tether (K = 100), ringing start
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies:
  - {name: lower, mass: 500}
  - {name: upper, mass: 500}
tether:
  # K = EA / (l0 m_r n^2) = 100; damping c = 2 m_r l0 * 2.0e-4 1/s.
  - {name: tether, length: 20.0e+3, EA: 669, damping: 2000}
initial:
  stretch: 100      # m, 1/6.2 of the equilibrium stretch (618.7 m): the tether stays taut
run:
  orbits: 4
  dt_out: 10
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: energy_never_increases
    measure: energy-increase
    column: state
    expected: zero
    tolerance: 1.0e-7
    reason: "dE/dt = -c l0 e'^2 <= 0 exactly, so E never rises above its lowest value so far; a correct simulator shows only quadrature and integration error: 0 in CM-relative coordinates, 3.3e-8 for DOP853 at rtol 1e-12 in inertial axes (rounding of 6.7e6 m coordinates; 3 times margin); an energy source must outrun the dissipation: a velocity error growing to 3.2e-6 over the run is the smallest that shows"
    control: {kind: velocity-drift, size: 1.0e-5}
  - name: decay_rate
    measure: decay-rate
    column: tether.length
    expected: damped-dumbbell.decay_longitudinal
    tolerance: 1.0e-3
    reason: "the exact linear damped solution; the stretch is 1/6.2 of the static one, so O(amplitude) nonlinearity is small but present"
    control: {kind: decay, size: 3.0e-3}
