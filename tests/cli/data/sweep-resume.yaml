# tests/cli/sweep_resume.py: five quick runs but the third (a long t_end),
# which is still running when the test interrupts the sweep.
sweep: resume
case: libration-in-1km
combine: zip
parameters:
  t_end: [2700, 2800, 1.0e+6, 2900, 3000]
  rtol: [1.0e-8, 1.0e-9, 1.0e-10, 1.0e-10, 1.0e-8]
record:
  checks: []
  columns: [line.theta, tether.tension]
