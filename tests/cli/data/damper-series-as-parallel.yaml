# damper-series-ringdown with its unit declared a parallel damper (no
# arrangement key): the record of the series run then shows energy rising,
# because the unit's deformation is counted as tether stretch (the negative
# control of the energy with a series unit: validate_series_damper_as_parallel).
id: damper-series-ringdown
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit: {altitude: 300.0e+3, inclination_deg: 0}
bodies:
  - {name: lower, mass: 5000}
  - {name: upper, mass: 5000}
tether:
  - {name: tether, length: 1.0e+4, EA: 2.5e+5, damper: {stiffness: 25, dashpot: 420.44820762685737}}
initial: {stretch: 1.0}
run: {t_end: 400, dt_out: 0.5, integrator: auto, rtol: 1.0e-12}
checks:
  - name: energy_never_increases
    measure: energy-increase
    column: state
    expected: zero
    tolerance: 1.0e-7
    reason: "as damper-series-ringdown's"
