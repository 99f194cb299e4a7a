id: damper-series-ringdown
description: "the seed report's longitudinal damper, in series with the tether, tuned: 2 x 5000 kg on a 10 km tether (k = 25 N/m), a unit of a spring k beside the optimal dashpot in line with it, ringing start; decay of the longitudinal mode and energy never rising"
# The unit (docs/analytic/longitudinal-damper.md, "The damper in series"):
# a spring kd in parallel with a dashpot c, in series with the segment's
# elastic tether; its state is the unit's deformation z, T = EA (l - l0 - z)/l0,
# c z' = T - kd z. Its spring is the segment's stiffness at the start,
# kd = EA/l0 = 25 N/m, so that it deforms as much as the tether stretches
# (4.0 m each in the equilibrium); its dashpot the series rule's optimum
# for the segment's mode (reduced mass m_r = 2500 kg, omega0 =
# sqrt(k/m_r) = 0.1 rad/s): c = 2^(3/4) kd/omega0 = 420.44820762685737 N s/m
# (`tetherbench analytic damper-dumbbell arrangement=series`:
# dashpot_tuned), damping ratio (sqrt 2 - 1)/2 = 0.2071.
gravity:
  mu: 3.986004418e+14   # m^3/s^2, Earth
  Re: 6378137.0         # m
orbit:
  altitude: 300.0e+3
  inclination_deg: 0
bodies:
  - {name: lower, mass: 5000}
  - {name: upper, mass: 5000}
tether:
  - {name: tether, length: 1.0e+4, EA: 2.5e+5, damper: {stiffness: 25, dashpot: 420.44820762685737, arrangement: series}}
initial:
  stretch: 1.0      # m; the static stretch is 8.0 m (4.0 m the tether's, 4.0 m the unit's): the tether stays taut
run:
  t_end: 400
  dt_out: 0.5
  integrator: auto
  rtol: 1.0e-12
checks:
  - name: energy_never_increases
    measure: energy-increase
    column: state
    expected: zero
    tolerance: 1.0e-7
    reason: "dE/dt = -c z'^2 <= 0 with the unit's spring energy kd z^2/2 in E (z = tether.damper_force/kd; the tether's own stretch l - l0 - z), so E never rises above its lowest value so far; measured 0 in CM-relative coordinates (the unit counted as parallel: 3.9e-4, tests/cli); the peer (bench/peers) 0, inertial 2.3e-11, 7.3e-13 (rtol 1e-11, 1e-12); 1e-7 as damper-ringdown's, for a simulator in inertial axes (rounding of 6.7e6 m coordinates); a velocity error growing to 2.1e-7 is the smallest that shows"
    control: {kind: velocity-drift, size: 1.0e-6}
  - name: decay_rate
    measure: decay-rate
    column: tether.length
    expected: damper-dumbbell.decay_longitudinal
    tolerance: 1.0e-3
    reason: "the exact linear solution (the series quintic of docs/analytic/longitudinal-damper.md; simulated, fitted to 3e-8 omega); the measure's two-window spectral estimate is biased 2.8e-4 here (the independent peer: 2.79e-4) by the unit's real root and the libration's slow modulation of the stretch: 1e-3 is 3.6 times that; a dashpot half or twice the optimum moves the decay by 40 % and 23 %, the parallel damper's quintic for the same numbers by 19 %"
    control: {kind: decay, size: 3.0e-3}
