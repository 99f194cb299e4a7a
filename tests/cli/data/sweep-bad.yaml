sweep: bad
case: libration-in-1km
parameters:
  rtol: [1.0e-8]
  integrator: [bdf, rk4]
