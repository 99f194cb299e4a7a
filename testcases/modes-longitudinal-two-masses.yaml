id: modes-longitudinal-two-masses
description: longitudinal modes of a massive tether between end masses M1 = 5 m_t and M2 = 2 m_t, node-based beads
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies:
  - {name: lower, mass: 50}
  - {name: upper, mass: 20}
tether:
  # c = sqrt(EA/rho) = 6235 m/s: beta1 = 0.8019296 gives omega1 = 5.0 rad/s,
  # 4300 n: the orbital O(n^2/omega^2) shift is ~5e-8.
  - {name: tether, length: 1000, EA: 3.888e+5, mass: 10, beads: 16, discretisation: node}
initial:
  # u(s) = A s^ about the middle: 2A = 4.0e-5 m, a third of the static stretch.
  ring: {direction: longitudinal, legendre: [0, 2.0e-5]}
run:
  t_end: 20
  dt_out: 0.01
  integrator: auto
  rtol: 1.0e-8
checks:
  - name: omega1
    measure: frequency
    column: upper.x
    expected: longitudinal-modes.omega[1]
    tolerance: 2.0e-4
    reason: "discretisation: the N = 16 bead model's own mode 1 is 1.78e-4 from the continuum (O(N^-2), see converge)"
    control: {kind: frequency, size: 6.0e-4}
  - name: omega2
    measure: frequency
    column: upper.x
    expected: longitudinal-modes.omega[2]
    tolerance: 2.0e-3
    reason: "discretisation: the N = 16 bead model's own mode 2 is 1.80e-3 from the continuum (O(N^-2), see converge)"
    control: {kind: frequency, size: 6.0e-3}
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
