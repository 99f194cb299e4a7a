# An infinite mass in the middle of the chain, line 8.
id: infinite-middle
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: lower, mass: 100}
  - {name: middle, mass: .inf}
  - {name: upper, mass: 100}
tether:
  - {name: s1, length: 1000, EA: 2.0e+4}
  - {name: s2, length: 1000, EA: 2.0e+4}
run:
  t_end: 100
  dt_out: 10
