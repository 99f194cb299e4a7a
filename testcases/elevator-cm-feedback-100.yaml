id: elevator-cm-feedback-100
description: "space elevator: elevator-balanced-100 with tether 1's balance closed on the station's offset from the CM (a lead compensator, gain 2, lead 100 s, lag 20 s): the station held within 2.5 mm, not 1.21 cm"
# The system, orbit and crawl of elevator-balanced-100 (its comments): four
# masses on massless undamped Kevlar tethers, the RE crawl of 10 m after a
# 1000 s lag (1/alpha = 100 s, gamma 4, Dt = 500 s), tether 1 (s1)
# balancing it with the feedforward f dl, f = m_elevator / m_lower = 0.476.
# The feedback (docs/elevator-scenarios.md, "Tether 1's CM feedback"): s1's
# unstretched length gains a state z, l0 = 10000 m + f dl(t - 1000 s) + z,
#   lag z' = -z - (gain / g) (e + lead e'),
# e the station's offset from the CM along the CM's local vertical less its
# start value (station.x - station.x(0); the s1.cm_error column), g = m_lower / M
# = 10496.6 / 265496.6 = 0.03954 its quasi-static de/dz. A lead
# compensator centred at 1/sqrt(lead lag) = 0.0224 rad/s, s1's longitudinal
# mode (0.0233 rad/s, 270 s: the lower platform on s1): with the mode alone
# the closed loop's roots are a pair at 88 s, damping ratio 0.24, and a real
# one of 67 s, all slower than the chain's fastest mode (56 s, the
# elevator between s2 and s3); the low-frequency error is divided by
# 1 + gain = 3. The open loop's 1.21 cm is mostly s1's and s3's modes
# ringing after the crawl (0.0231 and 0.0242 rad/s), which the loop damps:
# they leave the spectrum of station.x, whose strongest line is then
# 0.66 mm at 0.0018 rad/s (the orbit's J2 and libration forcing).
orbit: elevator-orbit
system: elevator1   # the data base's four masses on massless tethers s1, s2, s3 (testcases/database.yaml; tetherbench database elevator1)
crawl: {law: re, distance: 10, alpha_inv: 100, gamma: 4, delay: 500, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3, balances: s1, feedback: {holds: station, gain: 2, lead: 100, lag: 20}}
run:
  t_end: 10000
  dt_out: 5     # the fastest mode (the elevator between s2 and s3, longitudinal) is 56.2 s; the loop's 88 s pair is slower
  integrator: auto
  rtol: 1.0e-13   # as elevator-balanced-100
checks:
  - name: cm_held
    measure: max-change
    column: station.x
    expected: zero
    tolerance: 2.5e-3
    reason: "the station's largest radial departure from where it started relative to the system CM (m), at most 2.5 mm: measured 1.942 mm (bdf rtol 1e-13; bdf, dirk, erk at 1e-12 agree to 1e-10 m), during the crawl; after 5000 s 1.06 mm (the orbit's forcing, divided by 1 + gain); against 1.21 cm open loop (elevator-balanced-100, or this case with the gain 0, tests/simulator/test_feedback.c); a station that drifts 1.5 times as far fails it"
    control: {kind: amplitude, size: 0.5}
  - name: l0_feedback_bounded
    measure: max-change
    column: s1.l0_feedback
    expected: zero
    tolerance: 0.2
    reason: "the feedback's part z of s1's unstretched length (m), at most 0.2 m: measured 0.141 m (0.1410466 m at every integrator), 3 % of the feedforward's 4.76 m, ending at -0.0175 m (the trim of the quasi-static factor that the tethers' changed stretch needs); s1's l0 rate peaks at 1.40 cm/s; a sign error grows without bound (tests/simulator/test_feedback.c), and a feedback 1.5 times as large fails it"
    control: {kind: amplitude, size: 0.5}
