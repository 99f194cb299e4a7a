id: dissipation-monotone
description: Kelvin-Voigt damping of the longitudinal mode, 2 x 500 kg on a 20 km tether (K = 100), ringing start
orbit:
  altitude: 300e3
  inclination_deg: 28.5
bodies:
  - {name: lower, mass: 500}
  - {name: upper, mass: 500}
tether:
  # K = EA / (l0 m_r n^2) = 100; damping c = 2 m_r l0 * 2e-4 1/s.
  - {name: tether, length: 20e3, EA: 669, damping: 2000}
initial:
  stretch: 100      # m, a sixth of the equilibrium stretch (618 m): the tether stays taut
run:
  orbits: 4
  dt_out: 10
  integrator: bdf
  rtol: 1e-12
checks:
  - name: energy_never_increases
    measure: energy-increase
    column: state
    expected: zero
    tolerance: 1e-14
    reason: "dE/dt = -c l0 e'^2 <= 0 exactly; the 17-digit file and rtol 1e-12 resolve E to ~1e-15 of its value between rows"
  - name: decay_rate
    measure: decay-rate
    column: tether.length
    expected: damped-dumbbell.decay_longitudinal
    tolerance: 1e-3
    reason: "the exact linear damped solution; the stretch is 1/3 of the static one, so O(amplitude) nonlinearity is small but present"
