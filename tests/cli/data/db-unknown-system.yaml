id: db-unknown
system: tss2
orbit: tss1-orbit
run: {orbits: 1, dt_out: 10}
