#!/usr/bin/python3
"""work_precision: error against CPU time of every tetherbench integrator and
of the scipy peers, on the TSS-like bead chain of bench/bench_beads.c.

The system: 1e5 kg orbiter and 500 kg subsatellite at the ends of a 20 km,
146 kg tether (EA 6e4 N) split into N node beads, 300 km circular orbit at
28.5 deg, spherical gravity, started 5 deg in plane at rest in the orbital
frame, one orbit with a row every 100 s.

For each N: a reference (tetherbench erk at rtol 1e-12); a check that the
peers reproduce it from its own t = 0 row (scipy DOP853 at rtol 1e-12 must
agree to 1e-10 of the tether length, else the peer figures are not printed);
then every method at rtols 1e-5 .. 1e-11, each run REPEATS times interleaved,
its CPU seconds the minimum (integration only: tetherbench's reported CPU,
the peers' solve_ivp call). Error: the largest distance between a body's
position and the reference's, over every body and row, over the tether
length.

Prints a Markdown table: per method the CPU seconds per orbit at matched
errors 1e-6, 1e-8 and 1e-10 (log-log interpolation along the method's
error-CPU front) and the ratio best peer / best tetherbench. Writes
every point to DIR/points.csv and the plot (log axes) to DIR/work-precision.svg.

    /usr/bin/python3 bench/work_precision.py [--beads 10,30,100] [--repeats 3]
        [--tetherbench build/cli/tetherbench] [--dir bench-out] [--quick]

Needs the bench dependencies (scripts/install-bench-deps) for the peers; with
--no-peers only tetherbench's integrators run.
"""

import argparse
import html
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PEER = os.path.join(HERE, "peers", "inertial_peer.py")
L = 20.0e3

CASE = """id: work-precision-n{n}
description: TSS-like chain, {n} node beads, 5 deg in-plane start (bench/work_precision.py)
gravity: {{mu: 3.986004418e+14, Re: 6378137.0}}
orbit: {{altitude: 300.0e+3, inclination_deg: 28.5}}
bodies:
  - {{name: orbiter, mass: 1.0e+5}}
  - {{name: subsatellite, mass: 500}}
tether:
  - {{name: tether, length: 20.0e+3, EA: 6.0e+4, mass: 146, beads: {n}, discretisation: node}}
initial: {{in_plane_deg: 5}}
run: {{orbits: {orbits}, dt_out: 100, integrator: bdf, rtol: 1.0e-9}}
"""

# name, how it is run; tetherbench methods first
OURS = [("tetherbench bdf", ["--integrator", "bdf"]),
        ("tetherbench bdf order <= 2", ["--integrator", "bdf", "--max-order", "2"]),
        ("tetherbench erk", ["--integrator", "erk"]),
        ("tetherbench dirk", ["--integrator", "dirk"]),
        ("tetherbench dirk 7-stage", ["--integrator", "dirk", "--dirk-stages", "7"])]
# the peers in the two formulations a user would write: inertial body states
# (absolute tolerances rtol times the orbit radius and speed) and offsets
# from the CM (rtol times the tether's size)
PEERS = [("scipy DOP853 inertial (numba rhs)", ["--method", "DOP853", "--formulation", "inertial"]),
         ("scipy DOP853 relative (numba rhs)", ["--method", "DOP853", "--formulation", "relative"]),
         ("scipy Radau relative (sparse FD Jacobian)", ["--method", "Radau", "--formulation", "relative"])]


def read_positions(path):
    """{body: [(x, y, z) per row]} of a uniform CSV."""
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    head = rows[0].strip().split(",")
    cols = {}
    for j, name in enumerate(head):
        if "." in name:
            body, comp = name.rsplit(".", 1)
            if comp in ("x", "y", "z") and body not in ("cm", "line"):
                cols.setdefault(body, [None] * 3)["xyz".index(comp)] = j
    data = [[float(v) for v in r.split(",")] for r in rows[1:]]
    return {b: [(d[c[0]], d[c[1]], d[c[2]]) for d in data] for b, c in cols.items()}


def error(ref, path):
    got = read_positions(path)
    worst = 0.0
    for body, pts in ref.items():
        if body not in got or len(got[body]) != len(pts):
            raise RuntimeError(f"{path}: body {body} missing or rows differ")
        for p, q in zip(pts, got[body]):
            worst = max(worst, math.dist(p, q))
    return worst / L


def run_ours(exe, case, args, rtol, out):
    cmd = [exe, "run", case, "--quiet", "--rtol", f"{rtol:g}", "-o", out] + args
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {r.stderr.strip()}")
    # integration only, as the peers' solve_ivp call: the run's CPU less its
    # writing of the CSV rows
    m = re.search(r"([0-9.]+) CPU s, ([0-9.]+) s of it writing", r.stderr)
    return float(m.group(1)) - float(m.group(2))


def run_peer(case, args, rtol, out, initial_from):
    cmd = ["/usr/bin/python3", PEER, case, "-o", out, "--rtol", f"{rtol:g}",
           "--initial-from", initial_from] + args
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {r.stderr.strip()}")
    m = re.search(r"cpu ([0-9.]+) s integrating", r.stderr)
    return float(m.group(1))


def front(points):
    """The error-CPU front: (error, cpu) sorted by error, keeping only points
    no other point beats on both."""
    pts = sorted(points)
    out = []
    for e, c in pts:
        if not out or c < out[-1][1]:
            out.append((e, c))
    return out


def cpu_at(points, target):
    """CPU seconds at error `target` by log-log interpolation along the front;
    None outside the measured range."""
    f = front(points)
    for (e0, c0), (e1, c1) in zip(f, f[1:]):
        if e0 <= target <= e1:
            if e1 == e0:
                return c0
            w = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(c0) + w * (math.log(c1) - math.log(c0)))
    if f and f[-1][0] <= target:
        return f[-1][1]  # every point is more accurate: the cheapest bounds it
    return None


def svg_plot(series, path):
    """Error against CPU, log axes: one polyline per (N, method)."""
    W, H, ml, mb, mt, mr = 900, 560, 70, 50, 20, 330
    pts = [p for s in series for p in s[2]]
    if not pts:
        return
    ex = [math.log10(e) for e, _ in pts if e > 0]
    cx = [math.log10(c) for _, c in pts if c > 0]
    x0, x1 = math.floor(min(cx)), math.ceil(max(cx))
    y0, y1 = math.floor(min(ex)), math.ceil(max(ex))
    X = lambda c: ml + (math.log10(c) - x0) / (x1 - x0) * (W - ml - mr)
    Y = lambda e: mt + (y1 - math.log10(e)) / (y1 - y0) * (H - mt - mb)
    colours = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666"]
    dashes = {10: "", 30: "6,3", 100: "2,2"}
    s = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H}" fill="white"/>']
    for k in range(x0, x1 + 1):
        s.append(f'<line x1="{X(10**k):.1f}" y1="{mt}" x2="{X(10**k):.1f}" y2="{H - mb}" stroke="#ddd"/>')
        s.append(f'<text x="{X(10**k):.1f}" y="{H - mb + 16}" text-anchor="middle">1e{k}</text>')
    for k in range(y0, y1 + 1):
        s.append(f'<line x1="{ml}" y1="{Y(10**k):.1f}" x2="{W - mr}" y2="{Y(10**k):.1f}" stroke="#ddd"/>')
        s.append(f'<text x="{ml - 6}" y="{Y(10**k) + 4:.1f}" text-anchor="end">1e{k}</text>')
    s.append(f'<text x="{(ml + W - mr) / 2}" y="{H - 12}" text-anchor="middle">CPU seconds per orbit</text>')
    s.append(f'<text x="16" y="{(mt + H - mb) / 2}" transform="rotate(-90 16 {(mt + H - mb) / 2})" '
             f'text-anchor="middle">largest body-position error / tether length</text>')
    methods = []
    for n, m, p in series:
        if m not in methods:
            methods.append(m)
    for i, (n, m, p) in enumerate(series):
        col = colours[methods.index(m) % len(colours)]
        q = list(p)  # in rtol order: the method's path from loose to tight
        line = " ".join(f"{X(c):.1f},{Y(e):.1f}" for e, c in q if e > 0 and c > 0)
        s.append(f'<polyline points="{line}" fill="none" stroke="{col}" stroke-width="1.6" '
                 f'stroke-dasharray="{dashes.get(n, "")}"/>')
        for e, c in q:
            if e > 0 and c > 0:
                s.append(f'<circle cx="{X(c):.1f}" cy="{Y(e):.1f}" r="2.5" fill="{col}"/>')
    ly = mt + 10
    for j, m in enumerate(methods):
        s.append(f'<line x1="{W - mr + 20}" y1="{ly}" x2="{W - mr + 50}" y2="{ly}" stroke="{colours[j % len(colours)]}" '
                 f'stroke-width="2"/><text x="{W - mr + 56}" y="{ly + 4}">{html.escape(m)}</text>')
        ly += 18
    for n, d in dashes.items():
        s.append(f'<line x1="{W - mr + 20}" y1="{ly}" x2="{W - mr + 50}" y2="{ly}" stroke="black" '
                 f'stroke-dasharray="{d}"/><text x="{W - mr + 56}" y="{ly + 4}">N = {n}</text>')
        ly += 18
    s.append("</svg>")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(s) + "\n")
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--beads", default="10,30,100")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--orbits", type=float, default=1.0)
    ap.add_argument("--rtols", default="1e-5,1e-6,1e-7,1e-8,1e-9,1e-10,1e-11")
    ap.add_argument("--tetherbench", default=os.path.join(HERE, "..", "build", "cli", "tetherbench"))
    ap.add_argument("--dir", default="bench-out")
    ap.add_argument("--no-peers", action="store_true")
    ap.add_argument("--skip", action="append", default=[], metavar="TEXT",
                    help="leave out the methods whose name contains TEXT (e.g. Radau: minutes a run at N = 100)")
    ap.add_argument("--quick", action="store_true", help="N = 10 only, one repeat, rtols 1e-6 .. 1e-10")
    a = ap.parse_args()
    if a.quick:
        a.beads, a.repeats, a.rtols = "10", 1, "1e-6,1e-8,1e-10"
    beads = [int(x) for x in a.beads.split(",")]
    rtols = [float(x) for x in a.rtols.split(",")]
    os.makedirs(a.dir, exist_ok=True)
    methods = [m for m in OURS + ([] if a.no_peers else PEERS) if not any(t in m[0] for t in a.skip)]
    series = []
    table = {}
    with open(os.path.join(a.dir, "points.csv.tmp"), "w") as pts_file:
        pts_file.write("beads,method,rtol,error,cpu_s_per_orbit\n")
        for n in beads:
            case = os.path.join(a.dir, f"tss-n{n}.yaml")
            with open(case, "w") as f:
                f.write(CASE.format(n=n, orbits=a.orbits))
            ref_csv = os.path.join(a.dir, f"ref-n{n}.csv")
            print(f"N = {n}: reference (erk, rtol 1e-12) ...", file=sys.stderr)
            run_ours(a.tetherbench, case, ["--integrator", "erk"], 1e-12, ref_csv)
            ref = read_positions(ref_csv)
            use_peers = not a.no_peers
            if use_peers:
                chk = os.path.join(a.dir, f"peer-check-n{n}.csv")
                run_peer(case, ["--method", "DOP853", "--formulation", "relative"], 1e-12, chk, ref_csv)
                agree = error(ref, chk)
                print(f"N = {n}: scipy DOP853 at rtol 1e-12 from the reference's t = 0 row: {agree:.2e} of L",
                      file=sys.stderr)
                if agree > 1e-10:
                    print(f"N = {n}: the peer does not reproduce the reference (above 1e-10): peers left out",
                          file=sys.stderr)
                    use_peers = False
            points = {name: {} for name, _ in methods}
            for rep in range(a.repeats):
                for rtol in rtols:
                    for name, args in methods:
                        is_peer = not name.startswith("tetherbench")
                        if is_peer and not use_peers:
                            continue
                        out = os.path.join(a.dir, "run.csv")
                        try:
                            cpu = (run_peer(case, args, rtol, out, ref_csv) if is_peer
                                   else run_ours(a.tetherbench, case, args, rtol, out))
                        except RuntimeError as exc:
                            print(f"N = {n}: {name} rtol {rtol:g}: failed: {exc}", file=sys.stderr)
                            continue
                        e = error(ref, out)
                        cpu /= a.orbits
                        old = points[name].get(rtol)
                        points[name][rtol] = (e, cpu if old is None else min(cpu, old[1]))
                        print(f"N = {n} [{rep + 1}/{a.repeats}] {name} rtol {rtol:g}: error {e:.2e}, "
                              f"{cpu:.3f} CPU s/orbit", file=sys.stderr)
            for name, _ in methods:
                p = list(points[name].values())
                for rtol, (e, c) in sorted(points[name].items()):
                    pts_file.write(f"{n},{name},{rtol:g},{e:.3e},{c:.4f}\n")
                if p:
                    series.append((n, name, p))
                table[(n, name)] = p
    os.replace(os.path.join(a.dir, "points.csv.tmp"), os.path.join(a.dir, "points.csv"))
    svg_plot(series, os.path.join(a.dir, "work-precision.svg"))

    targets = [1e-6, 1e-8, 1e-10]
    fmt = lambda v: "-" if v is None else f"{v:.3g}"
    print("CPU seconds per orbit at matched error (largest body-position error / L):\n")
    print("| N | error | " + " | ".join(name for name, _ in methods) + " | best peer / best tetherbench |")
    print("|---|---|" + "---|" * len(methods) + "---|")
    for n in beads:
        for t in targets:
            vals = [cpu_at(table.get((n, name), []), t) for name, _ in methods]
            ours = [v for (name, _), v in zip(methods, vals) if name.startswith("tetherbench") and v]
            peers = [v for (name, _), v in zip(methods, vals) if not name.startswith("tetherbench") and v]
            ratio = f"{min(peers) / min(ours):.2f}" if ours and peers else "-"
            print(f"| {n} | {t:.0e} | " + " | ".join(fmt(v) for v in vals) + f" | {ratio} |")
    print(f"\npoints: {os.path.join(a.dir, 'points.csv')}; plot: {os.path.join(a.dir, 'work-precision.svg')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
