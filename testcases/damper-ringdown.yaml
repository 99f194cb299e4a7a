id: damper-ringdown
description: "the longitudinal damper, tuned: 2 x 5000 kg on a 10 km tether (k = 25 N/m), a spring of k in series with the optimal dashpot, ringing start; decay of the longitudinal mode and energy never rising"
# The damper (docs/analytic/longitudinal-damper.md): a spring kd in series with a dashpot c, in
# parallel with the segment; its state is the dashpot's elongation. Its
# spring is the segment's stiffness at the start, kd = EA/l0 = 25 N/m; its
# dashpot the tuning rule's optimum for the segment's mode (reduced mass
# m_r = 2500 kg, omega0 = sqrt(kd/m_r) = 0.1 rad/s): c = 2^(-3/4) kd/omega0
# = 148.65088937534014 N s/m (`tetherbench analytic damper-dumbbell`:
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
  - {name: tether, length: 1.0e+4, EA: 2.5e+5, damper: {stiffness: 25, dashpot: 148.65088937534014}}
initial:
  stretch: 1.0      # m; the static stretch is 4.0 m: the tether stays taut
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
    reason: "dE/dt = -F^2/c <= 0 with the damper's force F (tether.damper_force; its spring's energy F^2/(2 kd) is in E), so E never rises above its lowest value so far; measured 9.6e-16 in CM-relative coordinates; 1e-7 as dissipation-monotone's, for a simulator in inertial axes (rounding of 6.7e6 m coordinates); a velocity error growing to 2.1e-7 over the run is the smallest that shows"
    control: {kind: velocity-drift, size: 1.0e-6}
  - name: decay_rate
    measure: decay-rate
    column: tether.length
    expected: damper-dumbbell.decay_longitudinal
    tolerance: 1.0e-3
    reason: "the exact linear solution (the quintic of docs/analytic/longitudinal-damper.md; simulated, fitted to 1e-8); the measure's two-window spectral estimate is biased 1.5e-4 here by the damper's real root (gone after a period) and the libration's slow modulation of the stretch: 1e-3 is 6.6 times that; a dashpot half or twice the optimum moves the decay by 40 % and 23 %, no damper by 100 %"
    control: {kind: decay, size: 3.0e-3}
