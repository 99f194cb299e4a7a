id: libration-eccentric
description: forced pitch in an orbit of eccentricity 0.001, equal masses, 1 km
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m, Earth's equatorial radius (reference radius of the zonal terms)
orbit:
  altitude: 300.0e+3    # perigee
  eccentricity: 0.001
  inclination_deg: 28.5
bodies:
  - {name: lower, mass: 1000}
  - {name: upper, mass: 1000}
tether:
  - {name: tether, length: 1000, EA: 6.69e+6}
initial:
  # The forced solution theta = e sin(nu) at perigee: theta = 0, theta' = e n.
  in_plane_rate_n: 0.001
run:
  orbits: 10
  dt_out: 20
  integrator: auto
  rtol: 1.0e-11
checks:
  - name: pitch_amplitude
    measure: amplitude
    column: line.theta
    expected: eccentric-pitch.amplitude
    tolerance: 1.0e-2
    reason: "theta = e sin(nu) is first order in e: the line at n carries e (1 + O(e^2)), the free libration excited by the O(e^2) start error is ~3e-4 of it"
    control: {kind: amplitude, size: 3.0e-2}
