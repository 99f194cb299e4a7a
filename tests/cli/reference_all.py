#!/usr/bin/env python3
"""tetherbench reference --all regenerates every reference output, the same
bytes on 1 and 2 threads, each agreeing with the checked-in one.

Runs `reference --all` with --jobs 1 and --jobs 2 into fresh directories
(the second with --against the project's reference/ directory): both must
exit 0 and write the same files, byte for byte, one per case directory of
reference/, with the same standard output. Negative control: against a copy
of reference/ in which one value of wg3-massless's line.theta is moved by
3 times its error estimate, the command must exit 1 and report that
column as DISAGREE (the two files' estimates summed are the allowance, so 3
estimates is the smallest move that must be caught).

usage: reference_all.py EXE REFERENCE_DIR WORKDIR
"""
import filecmp
import os
import shutil
import subprocess
import sys


def run(exe, *args):
    p = subprocess.run([exe, "reference", "--all", "--quiet", *args], capture_output=True, text=True, timeout=600)
    print(f"reference --all {' '.join(args)}: exit {p.returncode}; {p.stderr.strip().splitlines()[-1:]}")
    return p


def main():
    exe, refdir, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    for d in ("one", "two", "three"):
        os.makedirs(os.path.join(work, d))
    os.chdir(work)
    cases = sorted(d for d in os.listdir(refdir) if os.path.isdir(os.path.join(refdir, d)))
    one = run(exe, "-d", "one", "--jobs", "1")
    two = run(exe, "-d", "two", "--jobs", "2", "--against", refdir)
    if one.returncode or two.returncode:
        sys.exit(f"exit {one.returncode} and {two.returncode}, expected 0: {one.stderr} {two.stderr}")
    made = sorted(os.listdir("one"))
    if made != cases or sorted(os.listdir("two")) != cases:
        sys.exit(f"the cases regenerated {made} are not those of {refdir}: {cases}")
    for c in cases:
        if not filecmp.cmp(f"one/{c}/reference.csv", f"two/{c}/reference.csv", shallow=False):
            sys.exit(f"{c}: --jobs 1 and --jobs 2 wrote different files")
    # --against adds its lines: without them, the same output in the same order
    kept = "".join(line for line in two.stdout.splitlines(True)
                   if not line.startswith("against ") and ": differ by " not in line)
    if kept != one.stdout:
        sys.exit(f"the standard output of --jobs 2 differs from --jobs 1's:\n{one.stdout}\n---\n{kept}")
    if two.stdout.count("against ") != len(cases) or "DISAGREE" in two.stdout:
        sys.exit(f"not every case agrees with {refdir}:\n{two.stdout}")
    # negative control: a reference moved by 3 error estimates (the allowance is 2)
    shutil.copytree(refdir, "moved")
    path = "moved/wg3-massless/reference.csv"
    with open(path) as f:
        lines = f.readlines()
    estimate = next(float(l.split(":")[1]) for l in lines if l.startswith("# error_estimate.line.theta:"))
    header = next(i for i, l in enumerate(lines) if l.startswith("t,"))
    names = lines[header].strip().split(",")
    row = lines[header + 100].strip().split(",")
    column = names.index("line.theta")
    scale = max(abs(float(l.split(",")[column])) for l in lines[header + 1:])
    row[column] = repr(float(row[column]) + 3 * estimate * scale)
    lines[header + 100] = ",".join(row) + "\n"
    with open(path, "w") as f:
        f.writelines(lines)
    three = run(exe, "-d", "three", "--jobs", "2", "--against", "moved")
    bad = [l for l in three.stdout.splitlines() if "DISAGREE" in l]
    if three.returncode != 1 or len(bad) != 1 or not bad[0].startswith("line.theta"):
        sys.exit(f"a moved reference: exit {three.returncode}, expected 1 with line.theta DISAGREE:\n{three.stdout}")
    print("identical")


if __name__ == "__main__":
    main()
