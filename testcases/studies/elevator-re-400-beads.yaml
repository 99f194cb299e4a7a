id: elevator-re-400-beads
description: "space elevator: elevator-re-400 (the 10 m RE crawl, 1/alpha = 400 s) on massive tethers, each segment split into beads: the convergence study in beads per segment (docs/elevator-scenarios.md, 'Massive tethers')"
# elevator-re-400's system and crawl with the tethers' own mass: Kevlar 29,
# 1 mm, density 1440 kg/m^3, 1.1309733552923255e-3 kg/m (s1 11.31 kg, s2
# 1.131 kg, s3 10.18 kg), node-based beads (docs/cases.md, 'Bodies and
# tether'); 1 bead per segment here, `tetherbench converge` sets 1, 2, 4, 8.
# The beads stay at their material coordinates: the crawl changes only the
# piece of s2 next to the elevator (lengthened by dl(t - 1000 s)) and the
# piece of s3 next to it (shortened by as much). The 9.92 m crawl passes no
# bead: the pieces next to the elevator are 1000/(N + 1) m (s2) and
# 9000/(N + 1) m (s3), 111 m and 1000 m at N = 8. The command is
# elevator-re-400's (solved for the massless chain: with the tethers' mass
# the static travel differs by the stretch's change, under 1 mm).
orbit: elevator-orbit
bodies:   # lower end first
  - {name: lower, mass: 10496.6}      # kg: elevator-re-400's (the CM at the station, massless tethers)
  - {name: station, mass: 2.4e+5}     # kg, representative
  - {name: elevator, mass: 5000}      # kg, representative
  - {name: upper, mass: 1.0e+4}       # kg, representative
tether:   # lower end first; mass = 1440 kg/m^3 x pi (1 mm)^2/4 x length
  - {name: s1, length: 10.0e+3, EA: 54977.871437821379, mass: 11.309733552923255, beads: 1}
  - {name: s2, length: 1000, EA: 54977.871437821379, mass: 1.1309733552923256, beads: 1}
  - {name: s3, length: 9000, EA: 54977.871437821379, mass: 10.178760197630929, beads: 1}
crawl: {law: re, distance: 9.9232863110544312, alpha_inv: 400, gamma: 4, delay: 1000, tau: 1.0e-3, start: 1000, lengthens: s2, shortens: s3}
run:
  t_end: 12000
  dt_out: 5
  integrator: bdf
  rtol: 1.0e-13
checks:
  - name: l0_rate_law
    measure: max-deviation
    column: s2.l0_rate
    expected: re-law.dl_rate
    tolerance: 1.0e-9
    reason: "the controlled rate of s2's whole unstretched length (its piece next to the elevator crawls) against the RE law's closed form dl'(t - 1000 s): the same formula, deviation 0; 1e-9 allows another evaluation of the closed form; a law 1e-8 too large fails it"
    control: {kind: amplitude, size: 1.0e-8}
  - name: travel_after_crawl
    measure: mean-change
    column: s2.length
    window: {from: 5817.4, to: 11371.0}   # one orbital period from 500 s after the crawl's end
    expected: 10
    tolerance: 1.0e-2
    reason: "s2's length along its beads (the elevator-station distance when straight) changes by the 10 m the command travels in the static equilibrium, within the issue's 1 %, averaged over one orbital period after the crawl; a travel 1.5 % long fails it"
    control: {kind: amplitude, size: 1.5e-2}
