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
  stretch: 100      # m, a sixth of the equilibrium stretch (618 m): the tether stays taut
run:
  orbits: 4
  dt_out: 10
  integrator: bdf
  rtol: 1.0e-12
checks:
  - name: energy_never_increases
    measure: energy-increase
    column: state
    expected: zero
    tolerance: 1.0e-8
    reason: "dE/dt = -c l0 e'^2 <= 0 exactly; between rows a correct simulator shows only the tidal-work quadrature and integration error (below 1e-9); an energy source must outrun the dissipation: a velocity error growing to 1.2e-5 over the run is the smallest that shows"
    control: {kind: velocity-drift, size: 2.0e-5}
  - name: decay_rate
    measure: decay-rate
    column: tether.length
    expected: damped-dumbbell.decay_longitudinal
    tolerance: 1.0e-3
    reason: "the exact linear damped solution; the stretch is 1/3 of the static one, so O(amplitude) nonlinearity is small but present"
    control: {kind: decay, size: 3.0e-3}
