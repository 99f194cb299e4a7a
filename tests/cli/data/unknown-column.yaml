# A check on a column the record does not have, line 17.
id: unknown-column
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: lower, mass: 1000}
  - {name: upper, mass: 1000}
tether:
  - {name: tether, length: 1000, EA: 1.0e+7}
run:
  t_end: 100
  dt_out: 10
checks:
  - name: theta_history
    measure: max-deviation
    column: tether.theta
    expected: libration-coupling.theta
    tolerance: 1.0e-2
    reason: "the second-order solution"
