id: elevator-mimcl-4km-beads
description: "space elevator: elevator-mimcl-4km's 4 km MIMCL crawl, without its series units, on massive Kevlar tethers; the elevator passes two beads of s3 (docs/elevator-scenarios.md, 'Passing beads')"
# elevator-mimcl-4km's system without its series units (a damper needs a
# massless segment) and crawl with the tethers' own mass, as in
# elevator-re-400-beads: Kevlar 29, 1 mm, density 1440 kg/m^3,
# 1.1309733552923255e-3 kg/m, node-based beads (docs/cases.md, 'Bodies and
# tether'): 1 bead in s1 (two 5000 m pieces) and s2 (two 500 m pieces), 4 in
# s3 (five 1800 m pieces, beads of 2.036 kg). The beads stay at their
# material coordinates; the elevator meets s3.b1 and s3.b2, 1800 m and
# 3600 m up s3, and passes each where the piece between them is down to
# pass_gap (its law's dl = 1800 - 0.001 m at t = 2574.28 s, 3600 - 0.001 m
# at t = 4080.20 s): the bead changes side, momentum and centre of mass
# kept, and joins s2. The command, 3964.1096765163793 m, is solved for the
# undamped massless chain (tests/simulator/test_elevator.c).
orbit: elevator-orbit
bodies:   # lower end first
  - {name: lower, mass: 10496.6}      # kg: elevator-re-400's (the CM at the station, massless tethers)
  - {name: station, mass: 2.4e+5}     # kg, representative
  - {name: elevator, mass: 5000}      # kg, representative
  - {name: upper, mass: 1.0e+4}       # kg, representative
tether:   # lower end first; mass = 1440 kg/m^3 x pi (1 mm)^2/4 x length
  - {name: s1, length: 10.0e+3, EA: 54977.871437821379, mass: 11.309733552923255, beads: 1}
  - {name: s2, length: 1000, EA: 54977.871437821379, mass: 1.1309733552923256, beads: 1}
  - {name: s3, length: 9000, EA: 54977.871437821379, mass: 10.178760197630929, beads: 4}
# pass_gap: the piece's unstretched length at which the bead changes side;
# the pass's error is first order in it (1.25e-3 m of position per metre
# of gap on this system, tests/simulator/test_elevator.c): 1e-3 m leaves
# about 1e-6 m
crawl: {law: mimcl, distance: 3964.1096765163793, alpha_inv: 400, gamma: 4, chi: 0.2, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3, pass_gap: 1.0e-3}
run:
  t_end: 11000   # one orbital period (5553.6 s) after the crawl's end and 500 s of settling
  dt_out: 5
  integrator: auto
  rtol: 1.0e-12   # the passes ring the gap piece: the elevator's acceleration differs by 5.4e-3 of its largest between rtol 1e-10 and 1e-11, 1.0e-3 between 1e-11 and 1e-12 (at the passes; 5e-5 away from them)
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: mimcl-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's whole unstretched length against the MIMCL law's closed form dl'(t - 1000 s), through both passes (the bead that joins s2 brings its piece, crawling, along): the same formula, deviation 0; 1e-9 allows another evaluation of the closed form; a law 1e-8 too large fails it"
    control: {kind: amplitude, size: 1.0e-8}
  - name: station_accel_history
    measure: max-deviation
    column: station.fx
    expected: reference
    tolerance: 6.6e-06
    reason: "the station's radial specific force: the reference (bdf, rtol 1.0e-12) has an error estimate of 3.83e-06; correct simulators of the same model reach dirk 4.6e-07, 9.3e-07 (rtol 1e-12, 1e-13), 1.5e-08 and 6.9e-08 (bdf, rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 9.3e-07; the pass gap halved and doubled departs by 6.1e-07 and 1.3e-06"
    control: {kind: amplitude, size: 2.0e-05}
  - name: elevator_accel_history
    measure: max-deviation
    column: elevator.f_along
    expected: reference
    tolerance: 1.6e-03
    reason: "the elevator's specific force along the piece above it: the reference (bdf, rtol 1.0e-12) has an error estimate of 1.04e-03, from the passes (the gap piece is stiff: 5e-5 of the largest away from them); correct simulators of the same model reach dirk 1.3e-04, 1.7e-04 (rtol 1e-12, 1e-13), 5.2e-06 and 9.8e-06 (bdf, rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 1.67e-04; the pass gap halved and doubled departs by 7.6e-06 and 1.1e-05"
    control: {kind: amplitude, size: 4.8e-03}
  - name: s2_tension_history
    measure: max-deviation
    column: s2.tension
    expected: reference
    tolerance: 2.7e-05
    reason: "s2's tension at the elevator (after a pass, the gap piece's): the reference (bdf, rtol 1.0e-12) has an error estimate of 1.56e-05; correct simulators of the same model reach dirk 1.9e-06, 3.6e-06 (rtol 1e-12, 1e-13), 7.5e-08 and 2.8e-07 (bdf, rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 3.59e-06; the pass gap halved and doubled departs by 1.6e-06 and 3.6e-06"
    control: {kind: amplitude, size: 8.0e-05}
  - name: theta_history
    measure: max-deviation
    column: line.theta
    expected: reference
    tolerance: 1.7e-09
    reason: "the line's in-plane angle: the reference (bdf, rtol 1.0e-12) has an error estimate of 2.8e-10; correct simulators of the same model reach dirk 2.3e-10, 2.4e-10 (rtol 1e-12, 1e-13), 4.5e-10 and 3.6e-10 (bdf, rows every 2.5 s, 1 s; compared at the reference's rows): the estimate + 3 x 4.53e-10; the pass gap halved and doubled departs by 5.7e-10 and 1.5e-09 (first order: the pass's error, about 1.2e-9 at this gap, is within the tolerance, so a pass made exactly passes)"
    control: {kind: amplitude, size: 5.0e-09}
  - name: travel_after_crawl
    measure: mean-change
    column: s2.length
    window: {from: 4927.3, to: 10480.9}   # one orbital period (5553.6 s) from 500 s after the crawl's end
    expected: 4000
    tolerance: 1.0e-2
    reason: "s2's length along its beads changes by the 4000 m the command travels in the static equilibrium of the massless chain, within the issue's 1 %, averaged over one orbital period after the crawl (measured 3999.954 m, the beads' mass and the passes included); a travel 1.5 % long fails it"
    control: {kind: amplitude, size: 1.5e-2}
