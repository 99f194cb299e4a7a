id: libration-in-60deg
description: large-amplitude (60 deg) in-plane libration, equal masses, stiff 1 km tether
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
  # K = EA / (l m_r n^2) = 1.0e+7: stretch changes over the swing are ~3/K.
  - {name: tether, length: 1000, EA: 6.69e+6}
initial:
  in_plane_deg: 60
run:
  orbits: 10
  dt_out: 10
  integrator: auto
  rtol: 1.0e-10
checks:
  - name: omega_at_60deg
    measure: frequency
    column: line.theta
    expected: libration.omega_at_amplitude
    tolerance: 1.0e-5
    reason: "the elliptic period is for a rigid dumbbell: elastic stretch over the swing (~3/K = 3e-7) and O((L/R)^2) = 2e-8 are neglected"
    control: {kind: frequency, size: 3.0e-5}
