# Tilted 70 deg out of plane the gravity gradient pushes along the line
# (3 cos^2 phi - 1 < 0 beats the centrifugal term): the upper segment s2,
# line 14, would be compressed. The simulator refuses such a start.
id: compressed
gravity: {mu: 3.986004418e+14, Re: 6378137.0}
orbit:
  altitude: 300.0e+3
bodies:
  - {name: lower, mass: 100}
  - {name: middle, mass: 1.0e+5}
  - {name: upper, mass: 100}
tether:
  - {name: s1, length: 1000, EA: 2.0e+4}
  - {name: s2, length: 1000, EA: 2.0e+4}
initial:
  out_of_plane_deg: 70
run:
  t_end: 100
  dt_out: 10
