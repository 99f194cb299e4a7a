# Work-precision of the four integrators on a quick case: each check's error
# against the CPU time, rtol from 1e-6 to 1e-10 (docs/sweeps.md).
sweep: work-precision
description: error of the libration frequency check against CPU seconds, rtol 1e-6 to 1e-10, bdf adams erk dirk
case: libration-in-1km
combine: product
parameters:
  integrator: [bdf, adams, erk, dirk]
  rtol: {log: [1.0e-6, 1.0e-10], count: 5}
record:
  checks: [omega_libration, omega_linearised]
  columns: [line.theta, tether.tension]
