#!/usr/bin/env python3
"""The slack-intervals check of wg3-impulse-slack through `tetherbench
validate`, on the suite's own record and on records edited as a wrong
simulator's would be.

The suite's record (rows every 0.5 s, the case's) passes with a shift of 0
(the reference's own rows and rule). Negative controls, each a copy of it:

  shifted  one interval's end moved later by 1.01 tolerances: the two taut
           rows after it lowered by the slope of the line through them
           times the shift, so the rule's zero of that line moves by
           exactly the shift (the same edit by 0.99 tolerances passes:
           the check's edge is where its tolerance says);
  missing  one interval's zero rows set to 0.5 N: the tether stays taut
           through that slack phase;
  pushing  every tension EA (l - l0)/l0, of either sign: the record of a
           tether that pushes, which never has zero tension.

Each control must exit 1 with slack_intervals failed and its message naming
the interval (its number, or every interval missing); every other check of
the case is unaffected by the edits and must still pass.

usage: slack_intervals.py EXE WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

CASE = "wg3-impulse-slack"
EA, L0 = 6.0e4, 20.0e3  # N, m: the data base's tss1 tether (testcases/database.yaml)


def read(path):
    with open(path) as f:
        lines = f.readlines()
    header = next(i for i, l in enumerate(lines) if not l.startswith("#"))
    names = lines[header].strip().split(",")
    rows = [l.strip().split(",") for l in lines[header + 1:]]
    return lines[:header + 1], names, rows


def write(path, head, rows):
    with open(path, "w") as f:
        f.writelines(head)
        f.writelines(",".join(r) + "\n" for r in rows)


def validate(exe, path):
    p = subprocess.run([exe, "validate", CASE, path, "--json"], capture_output=True, text=True, timeout=120)
    try:
        d = json.loads(p.stdout)
    except ValueError:
        sys.exit(f"{path}: exit {p.returncode}, no JSON verdict: {p.stdout} {p.stderr}")
    checks = {k["name"]: k for k in d["checks"]}
    return p.returncode, checks


def expect(cond, what):
    if not cond:
        sys.exit("FAILED: " + what)


def main():
    exe, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chdir(work)
    # the reference's own run (bdf, its rtol): its record is the reference's,
    # so the shift is 0 and the controls below move it by their own size
    # only (auto runs adams on this impulse: 3.2e-5 s from it)
    subprocess.run([exe, "run", CASE, "--integrator", "bdf", "--quiet", "-o", "own.csv"], check=True, timeout=120)
    rc, checks = validate(exe, "own.csv")
    slack = checks["slack_intervals"]
    tol = slack["tolerance"]
    print(f"own record: exit {rc}, slack_intervals {slack['measured']} (tolerance {tol})")
    expect(rc == 0 and slack["passed"] and slack["measured"] == 0, "the suite's own record passes with shift 0")
    others = [n for n in checks if n != "slack_intervals"]

    head, names, rows = read("own.csv")
    t = [float(r[0]) for r in rows]
    T_i = names.index("tether.tension")
    T = [float(r[T_i]) for r in rows]
    # the slack runs: [i, j) with zero tension
    runs, i = [], 0
    while i < len(T):
        if T[i] == 0:
            j = i
            while j < len(T) and T[j] == 0:
                j += 1
            runs.append((i, j))
            i = j
        else:
            i += 1
    print(f"{len(runs)} slack intervals in the record")
    expect(len(runs) == 56, "56 slack intervals (one orbit of 97.1 s cycles)")

    def fails_naming(path, words, what):
        rc, ch = validate(exe, path)
        k = ch["slack_intervals"]
        print(f"{what}: exit {rc}, slack_intervals measured {k['measured']}, {k.get('hint', '')[:160]}")
        expect(rc == 1 and not k["passed"], f"{what}: exit 1 with slack_intervals failed")
        expect(all(w in k.get("hint", "") for w in words), f"{what}: the message names {words}")
        expect(all(ch[n]["passed"] for n in others), f"{what}: the other checks still pass")
        return k

    # shifted: the end of the middle interval whose first taut row is far
    # enough from the crossing that lowering it keeps it taut
    for n in range(len(runs) // 2, len(runs)):
        b = runs[n][1]
        s = (T[b + 1] - T[b]) / (t[b + 1] - t[b])
        z = t[b] - T[b] / s
        if t[b] - z > 2 * tol:
            break
    for factor, fails in ((1.01, True), (0.99, False)):
        d = factor * tol
        edited = [list(r) for r in rows]
        for q in (b, b + 1):
            edited[q][T_i] = repr(T[q] - s * d)
        path = f"shifted-{factor}.csv"
        write(path, head, edited)
        if fails:
            k = fails_naming(path, [f"slack interval {n + 1} of 56", "ends", "later"],
                             f"end of interval {n + 1} {d:.6g} s later")
            expect(abs(k["measured"] - d) <= 1e-9, f"the measured shift is the edit's {d}")
        else:
            rc, ch = validate(exe, path)
            k = ch["slack_intervals"]
            print(f"end of interval {n + 1} {d:.6g} s later: exit {rc}, measured {k['measured']}")
            expect(rc == 0 and k["passed"] and abs(k["measured"] - d) <= 1e-9, "0.99 tolerances passes")

    # missing: interval 20's zero rows taut at 0.5 N
    edited = [list(r) for r in rows]
    i, j = runs[19]
    for q in range(i, j):
        edited[q][T_i] = "0.5"
    write("missing.csv", head, edited)
    fails_naming("missing.csv", ["slack interval 20 of the reference's 56", "missing"], "interval 20 missing")

    # pushing: the signed tension EA (l - l0)/l0 of every row
    L_i = names.index("tether.length")
    edited = [list(r) for r in rows]
    for r in edited:
        r[T_i] = repr(EA * (float(r[L_i]) - L0) / L0)
    expect(min(float(r[T_i]) for r in edited) < 0, "the pushing record has compression")
    write("pushing.csv", head, edited)
    fails_naming("pushing.csv", ["slack interval 1 of the reference's 56", "missing",
                                 "the record has 0 slack intervals"], "a tether that pushes")
    print("controls caught")


if __name__ == "__main__":
    main()
