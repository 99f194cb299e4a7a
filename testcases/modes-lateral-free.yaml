id: modes-lateral-free
description: in-plane lateral (Legendre) modes of a free massive tether with no end masses, cell-centred beads
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3
  inclination_deg: 28.5
bodies: []
tether:
  # 100 kg on 1 km: the gravity-gradient tension peaks at 1.5 rho n^2 L^2/4 =
  # 0.05 N, a strain of 5.0e-8 with EA = 1.0e+6 N (its effect on the modes).
  - {name: tether, length: 1000, EA: 1.0e+6, mass: 100, beads: 8, discretisation: cell}
initial:
  # P1 + P2 + P3 across the line in the orbit plane, 1 mm each: the pieces
  # lengthen by ~1.0e-9 m, far less than their static stretch (6.0e-6 m), and the
  # frequencies' amplitude dependence is ~1e-12.
  ring: {direction: in-plane, legendre: [0, 1.0e-3, 1.0e-3, 1.0e-3]}
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  # rtol 1e-8: the frequency errors (2.06e-8, 8.9e-10, 6.3e-9) are within
  # 2.6e-9 of rtol 1e-10's (2.05e-8, 7.9e-10, 3.7e-9), below the 2e-8 + 5e-8
  # the model itself leaves and 150 times below the tolerance, at 0.63 of
  # rtol 1e-10's CPU; at 1e-7 the largest error is 1.9e-8 (1.1e-8 for
  # omega_in2), at 1e-6 1.2e-7, where the integration starts to show.
  rtol: 1.0e-8
checks:
  - name: omega_in1
    measure: frequency
    column: tether.b1.y
    expected: lateral-modes.omega_in[1]
    tolerance: 1.0e-6
    every_n: true
    reason: "a cell-centred chain has the continuum's Legendre modes exactly for m < N; left: O((L/R)^2) = 2e-8 and the strain, 5e-8"
    control: {kind: frequency, size: 3.0e-6}
  - name: omega_in2
    measure: frequency
    column: tether.b1.y
    expected: lateral-modes.omega_in[2]
    tolerance: 1.0e-6
    every_n: true
    reason: "a cell-centred chain has the continuum's Legendre modes exactly for m < N; left: O((L/R)^2) = 2e-8 and the strain, 5e-8"
    control: {kind: frequency, size: 3.0e-6}
  - name: omega_in3
    measure: frequency
    column: tether.b1.y
    expected: lateral-modes.omega_in[3]
    tolerance: 1.0e-6
    every_n: true
    reason: "a cell-centred chain has the continuum's Legendre modes exactly for m < N; left: O((L/R)^2) = 2e-8 and the strain, 5e-8"
    control: {kind: frequency, size: 3.0e-6}
