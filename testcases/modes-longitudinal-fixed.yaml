id: modes-longitudinal-fixed
description: longitudinal modes of a massive tether from a fixed (infinite) lower mass, m_t/M2 = 0.1, node-based beads
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies:
  - {name: lower, mass: .inf}
  - {name: upper, mass: 100}
tether:
  # c = sqrt(EA/rho) = 16125 m/s: omega1 = 5.0 rad/s, 4300 n, so the orbital
  # O(n^2/omega^2) shift of the continuum modes is ~5e-8.
  - {name: tether, length: 1000, EA: 2.6e+6, mass: 10, beads: 16, discretisation: node}
initial:
  # u(s) = A (1 + s^), zero at the fixed end; 2A = 5.0e-5 m, a third of the
  # static stretch, so the tether never goes slack.
  ring: {direction: longitudinal, legendre: [2.5e-5, 2.5e-5]}
run:
  t_end: 20
  dt_out: 0.01
  integrator: auto
  rtol: 1.0e-8       # the ring is resolved to 1.0e-8 of 2.5e-5 m; bead-model agreement 3.5e-12
checks:
  - name: omega1
    measure: frequency
    column: upper.x
    expected: longitudinal-modes.omega[1]
    tolerance: 3.0e-5
    reason: "discretisation: the N = 16 bead model's own mode 1 is 2.74e-5 from the continuum (O(N^-2), see converge)"
    control: {kind: frequency, size: 9.0e-5}
  - name: omega2
    measure: frequency
    column: upper.x
    expected: longitudinal-modes.omega[2]
    tolerance: 1.6e-3
    reason: "discretisation: the N = 16 bead model's own mode 2 is 1.48e-3 from the continuum (O(N^-2), see converge)"
    control: {kind: frequency, size: 4.8e-3}
  - name: omega1_bead_model
    measure: frequency
    column: upper.x
    expected: bead-model:longitudinal-modes.omega[1]
    tolerance: 5.0e-8
    every_n: true
    reason: "the linearised bead model of the same N (a simulator with this case's discretisation): integration and comparator error only; 9e-10 ours, up to 2.0e-8 a DOP853 peer at rtol 1e-11 or 1e-12 with offsets from a body (2.5 times margin); the 2e-5 m ring needs coordinates relative to a body or the CM"
    control: {kind: frequency, size: 1.5e-7}
  - name: omega2_bead_model
    measure: frequency
    column: upper.x
    expected: bead-model:longitudinal-modes.omega[2]
    tolerance: 5.0e-8
    every_n: true
    reason: "the linearised bead model of the same N (a simulator with this case's discretisation): integration and comparator error only; 9e-10 ours, up to 2.0e-8 a DOP853 peer at rtol 1e-11 or 1e-12 with offsets from a body (2.5 times margin); the 2e-5 m ring needs coordinates relative to a body or the CM"
    control: {kind: frequency, size: 1.5e-7}
