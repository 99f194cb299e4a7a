# The suite's own simulator, as the 1987 Working Group's questionnaire
# describes a simulator (docs/reports.md has every field and the
# abbreviation key). Not a case: testcases/*.yaml are the cases, and this
# folder is not read as one. cpu_per_orbit_10_masses is measured when a
# report is made: one orbit of the tss1 system with 10 beads, timed.
name: tetherbench
institute: tetherbench project
features: lumped-mass bead model of an elastic, damped tether between point end masses on an orbit in zonal gravity
derived_from: none
stage: development
end_masses: [point]
tether:
  structure: [lumped-mass]
  properties: [elastic, damped]
control: []
environment:
  gravity: complex
restrictions: []
language: C17
availability: source, with the suite
outputs: uniform CSV (docs/output-format.md)
interactive: false
documentation: docs/simulator.md
cpu_per_orbit_10_masses: measured
category: verification suite reference simulator
