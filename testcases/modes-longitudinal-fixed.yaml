id: modes-longitudinal-fixed
description: longitudinal modes of a massive tether from a fixed (infinite) lower mass, m_t/M2 = 0.1, node-based beads
orbit:
  altitude: 300e3
  inclination_deg: 28.5
bodies:
  - {name: lower, mass: .inf}
  - {name: upper, mass: 100}
tether:
  # c = sqrt(EA/rho) = 16125 m/s: omega1 = 5.0 rad/s, 4300 n, so the orbital
  # O(n^2/omega^2) shift of the continuum modes is ~5e-8.
  - {name: tether, length: 1000, EA: 2.6e6, mass: 10, beads: 16, discretisation: node}
initial:
  # u(s) = A (1 + s^), zero at the fixed end; 2A = 5e-5 m, a third of the
  # static stretch, so the tether never goes slack.
  ring: {direction: longitudinal, legendre: [2.5e-5, 2.5e-5]}
run:
  t_end: 20
  dt_out: 0.01
  integrator: bdf
  rtol: 1e-8       # the ring is resolved to 1e-8 of 2.5e-5 m; bead-model agreement 3.5e-12
checks:
  - name: omega1
    measure: frequency
    column: upper.x
    expected: longitudinal-modes.omega1
    tolerance: 3e-5
    reason: "discretisation: the N = 16 bead model's own mode 1 is 2.74e-5 from the continuum (O(N^-2), see converge)"
  - name: omega2
    measure: frequency
    column: upper.x
    expected: longitudinal-modes.omega2
    tolerance: 1.6e-3
    reason: "discretisation: the N = 16 bead model's own mode 2 is 1.48e-3 from the continuum (O(N^-2), see converge)"
  - name: omega1_bead_model
    measure: frequency
    column: upper.x
    expected: bead-model:longitudinal-modes.omega1
    tolerance: 1e-8
    every_n: true
    reason: "the linearised bead model of the same N: integration and comparator error only"
  - name: omega2_bead_model
    measure: frequency
    column: upper.x
    expected: bead-model:longitudinal-modes.omega2
    tolerance: 1e-8
    every_n: true
    reason: "the linearised bead model of the same N: integration and comparator error only"
