sweep: failing
case: libration-in-1km
parameters:
  t_end: [600, 700]
record:
  checks: []
  columns: [nope]
