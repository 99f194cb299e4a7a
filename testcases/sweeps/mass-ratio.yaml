# A parametric study: the in-plane libration of the 1 km elastic tether as
# the subsatellite's mass goes from 50 kg to 50 t (mass ratio 5e-4 to 0.5),
# with the closed form's and the linearised model's frequency checked at each.
sweep: mass-ratio
description: in-plane libration frequency and tension against the subsatellite's mass (libration-in-1km)
case: libration-in-1km
parameters:
  bodies.subsatellite.mass: {log: [50.0, 5.0e+4], count: 7}
record:
  columns: [line.theta, tether.tension, tether.length]
