# 64 quick runs (8 subsatellite masses times 8 tolerances, two orbits each):
# the sweep whose --jobs 1 and --jobs 2 wall and CPU times docs/sweeps.md
# reports.
sweep: quick-64
description: libration-in-1km for two orbits, subsatellite 100 kg to 10 t, rtol 1e-6 to 1e-9
case: libration-in-1km
parameters:
  bodies.subsatellite.mass: {log: [100.0, 1.0e+4], count: 8}
  rtol: {log: [1.0e-6, 1.0e-9], count: 8}
  t_end: [10800]
record:
  columns: [line.theta, tether.tension]
