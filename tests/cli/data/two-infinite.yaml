# Both end bodies infinite (lines 7 and 8): the chain has nowhere to be.
id: two-infinite
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: lower, mass: .inf}
  - {name: upper, mass: .inf}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
run:
  t_end: 100
  dt_out: 10
