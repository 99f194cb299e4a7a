# max-deviation reads one column; 'state' (line 18) is the state-based
# measures' pseudo-column (this used to crash).
id: state-column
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
    column: state
    expected: libration-coupling.theta
    tolerance: 1.0e-2
    reason: "the second-order solution"
