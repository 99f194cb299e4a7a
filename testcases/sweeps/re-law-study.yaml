# The seed report's parametric study of the retarded exponential (RE) law:
# the 10 m crawl of elevator-re-400 with 1/alpha = 100, 200 and 400 s
# (Dt = 500, 500 and 1000 s; runs to 10000, 10000 and 12000 s), gamma 4,
# after the 1000 s settling lag. Recorded: the controlled rate against the
# law (the case's check that applies at every 1/alpha), and the statistics
# of the station's and the elevator's accelerations and of s2's tension.
sweep: re-law-study
description: the RE law's 1/alpha = 100, 200, 400 s (the seed report's parametric study), elevator-re-400's system
case: elevator-re-400
combine: zip
parameters:
  crawl.alpha_inv: [100, 200, 400]
  crawl.delay: [500, 500, 1000]
  t_end: [10000, 10000, 12000]
record:
  # the law's own check; the case's reference checks are of 1/alpha = 400 s
  checks: [l0_rate_law]
  columns: [station.fx, elevator.f_along, s2.tension]
