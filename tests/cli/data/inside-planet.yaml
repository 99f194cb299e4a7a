# The CM 1 m above the surface with a 1 km tether: the lower end starts
# underground. The orbit is line 5.
id: inside-planet
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 1.0
bodies:
  - {name: orbiter, mass: 1.0e+5}
  - {name: subsatellite, mass: 500}
tether:
  - {name: tether, length: 1000, EA: 2.0e+4}
run:
  t_end: 100
  dt_out: 10
