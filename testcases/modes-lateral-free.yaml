id: modes-lateral-free
description: in-plane lateral (Legendre) modes of a free massive tether with no end masses, cell-centred beads
orbit:
  altitude: 300e3
  inclination_deg: 28.5
bodies: []
tether:
  # 100 kg on 1 km: the gravity-gradient tension peaks at 1.5 rho n^2 L^2/4 =
  # 0.05 N, a strain of 5e-8 with EA = 1e6 N (its effect on the modes).
  - {name: tether, length: 1000, EA: 1e6, mass: 100, beads: 8, discretisation: cell}
initial:
  # P1 + P2 + P3 across the line in the orbit plane, 1 mm each: the pieces
  # lengthen by ~1e-9 m, far less than their static stretch (6e-6 m), and the
  # frequencies' amplitude dependence is ~1e-12.
  ring: {direction: in-plane, legendre: [0, 1e-3, 1e-3, 1e-3]}
run:
  orbits: 10
  dt_out: 20
  integrator: bdf
  rtol: 1e-10
checks:
  - name: omega_in1
    measure: frequency
    column: tether.b1.y
    expected: lateral-modes.omega_in1
    tolerance: 1e-6
    every_n: true
    reason: "a cell-centred chain has the continuum's Legendre modes exactly for m < N; left: O((L/R)^2) = 2e-8 and the strain, 5e-8"
  - name: omega_in2
    measure: frequency
    column: tether.b1.y
    expected: lateral-modes.omega_in2
    tolerance: 1e-6
    every_n: true
    reason: "a cell-centred chain has the continuum's Legendre modes exactly for m < N; left: O((L/R)^2) = 2e-8 and the strain, 5e-8"
  - name: omega_in3
    measure: frequency
    column: tether.b1.y
    expected: lateral-modes.omega_in3
    tolerance: 1e-6
    every_n: true
    reason: "a cell-centred chain has the continuum's Legendre modes exactly for m < N; left: O((L/R)^2) = 2e-8 and the strain, 5e-8"
