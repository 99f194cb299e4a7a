#!/usr/bin/env python3
"""The elevator's crawl on massive tethers, converged in beads per segment
(docs/elevator-scenarios.md, "Convergence in beads").

1. `tetherbench converge CASE --beads 1,2,4 --t-end 3000 --json`: the
   successive differences of each column shrink, at the order the bead
   model's statics predicts. With h = L/(N + 1) the piece length (node-based
   beads), the tension of a segment's piece next to a body is the
   continuum's at the piece's midpoint, h/2 from the end, where the tether's
   tidal load lambda 3 n^2 x makes the tension's gradient non-zero: first
   order in h (s2.tension, s3.tension, at the elevator 1 km above the CM).
   The station sits at the CM, where the load and so the gradient vanish,
   and a length sums its pieces' stretches (the midpoint rule): second order
   in h (station.fx, s2.length). Over N = 1, 2, 4 the differences of
   C/(N + 1)^p give a fitted order of log2((2^-p - 3^-p)/(3^-p - 5^-p)):
   0.322 for p = 1, 0.966 for p = 2. Tolerances: 0.1 and 0.2, the crawl's
   dynamics (the measured 0.374, 0.315 and 0.840, 0.817 in this build);
   the two laws are 0.64 apart, so each column's order must fail the other
   law's window (the negative control: an end tension converging like the
   station's, or a length like a tension, is caught).
2. What the difference from the massless four-mass model converges to: at
   t = 0 (the relative equilibrium) s2's tension at the elevator carries the
   tidal weight of s3's own mass above it, lambda 3 n^2 (x_u^2 - x_e^2)/2
   (x_e, x_u the elevator's and the upper platform's heights above the CM,
   from the records; n the orbit rate), 0.2183 N. The 4-bead record differs
   from elevator-re-400's by that within 1 % (measured 3.9e-4): the
   1/(N + 1) term (2e-3 at N = 4), J2 (9.6e-4 of the gradient) and the
   tidal field's curvature over the 10 km (x/R, 1.5e-3). Negative control:
   a tether 2 % lighter (its weight scaled) fails.

usage: converge_elevator_beads.py EXE CASE DIR
"""
import json
import math
import os
import subprocess
import sys

exe, case, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def fitted(p, ns=(1, 2, 4)):
    e = [(n + 1) ** -p for n in ns]
    d = [abs(e[i] - e[i + 1]) for i in range(len(ns) - 1)]
    return -math.log(d[1] / d[0]) / math.log(ns[1] / ns[0])


law = {"first": (fitted(1), 0.1), "second": (fitted(2), 0.2)}
expect = {"s2.tension": "first", "s3.tension": "first", "station.fx": "second", "s2.length": "second"}
out = subprocess.run([exe, "converge", case, "--beads", "1,2,4", "--t-end", "3000", "--columns", ",".join(expect),
                      "--json", "--quiet", "--jobs", "2"], capture_output=True, text=True)
check(out.returncode == 0, "converge exits 0 (%d: %s)" % (out.returncode, out.stderr.strip()))
study = json.loads(out.stdout)
for c in study["columns"]:
    name, order, d = c["column"], c["order"], c["differences"]
    mine, other = expect[name], "second" if expect[name] == "first" else "first"
    p, tol = law[mine]
    q, qtol = law[other]
    check(d[1] < d[0], "%s: the differences shrink (%.3e, %.3e)" % (name, d[0], d[1]))
    check(abs(order - p) <= tol, "%s: order %.3f, the %s-order law's %.3f within %g" % (name, order, mine, p, tol))
    check(abs(order - q) > qtol, "%s: negative control: order %.3f outside the %s-order law's %.3f +- %g" %
          (name, order, other, q, qtol))


def first_row(path):
    meta, header, row = {}, None, None
    for line in open(path):
        if line.startswith("#"):
            k, _, v = line[2:].partition(":")
            meta[k.strip()] = v.strip()
        elif header is None:
            header = line.strip().split(",")
        else:
            row = dict(zip(header, map(float, line.split(","))))
            break
    return meta, row


r = subprocess.run([exe, "run", "elevator-re-400", "--quiet", "--t-end", "10", "-o", os.path.join(work, "massless.csv")],
                   capture_output=True, text=True)
check(r.returncode == 0, "run elevator-re-400 (%s)" % r.stderr.strip())
_, m0 = first_row(os.path.join(work, "massless.csv"))
# 4 beads, converge's finest (the case file has 2)
path4 = os.path.join(work, "beads4.yaml")
with open(case) as f, open(path4, "w") as g:
    g.write(f.read().replace("beads: 2}", "beads: 4}"))
r = subprocess.run([exe, "run", path4, "--quiet", "--t-end", "10", "-o", os.path.join(work, "beads4.csv")],
                   capture_output=True, text=True)
check(r.returncode == 0, "run 4 beads (%s)" % r.stderr.strip())
meta, b4 = first_row(os.path.join(work, "beads4.csv"))
n = float(meta["orbit_rate"])
lam = 1440 * math.pi * 1e-6 / 4
weight = lam * 3 * n * n * (b4["upper.x"] ** 2 - b4["elevator.x"] ** 2) / 2
diff = b4["s2.tension"] - m0["s2.tension"]
check(abs(diff / weight - 1) <= 0.01, "s2.tension: the 4-bead chain less the massless one %.6f N, s3's tidal weight "
      "%.6f N (%.2e)" % (diff, weight, diff / weight - 1))
check(abs(diff / (0.98 * weight) - 1) > 0.01, "negative control: a tether 2 %% lighter (%.6f N) is outside 1 %%" %
      (0.98 * weight))
print("converge_elevator_beads: %s" % ("FAILED" if failures else "passed"))
sys.exit(1 if failures else 0)
