#!/usr/bin/env python3
"""An interrupted sweep, resumed, gives what an uninterrupted one gives.

Runs tests/cli/data/sweep-resume.yaml (five runs, the third slow) four ways
in a fresh directory: uninterrupted on 1 thread (the reference);
interrupted with SIGINT once two runs are in the journal, then resumed
with --resume on 2 threads; and uninterrupted on 2 threads. The CSV and
JSON outputs must be identical to the reference's apart from the
cpu_seconds values.

usage: sweep_resume.py EXE SPEC WORKDIR
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time


def sweep(exe, spec, prefix, *args):
    p = subprocess.run([exe, "sweep", spec, "-o", prefix, "--quiet", *args], capture_output=True, text=True,
                       timeout=300)
    print(f"sweep -o {prefix} {' '.join(args)}: exit {p.returncode}: {p.stdout.strip()} {p.stderr.strip()}")
    if p.returncode != 0:
        sys.exit(f"the sweep failed (exit {p.returncode}): {p.stderr}")
    return p.stdout


def untimed_csv(path):
    """The CSV with the cpu_seconds column's values replaced by CPU."""
    out, cpu = [], None
    with open(path) as f:
        for line in f:
            fields = line.rstrip("\n").split(",")
            if line.startswith("#"):
                out.append(line)
                continue
            if cpu is None:
                cpu = fields.index("cpu_seconds")
            else:
                fields[cpu] = "CPU"
            out.append(",".join(fields) + "\n")
    return "".join(out)


def untimed_json(path):
    with open(path) as f:
        text = f.read()
    value = json.loads(text)
    for run in value["runs"]:
        run["cpu_seconds"] = "CPU"
    return value


def run_lines(path):
    with open(path) as f:
        return sum(1 for line in f if line.startswith("run\t") and line.endswith("\n"))


def main():
    exe, spec, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chdir(work)
    sweep(exe, spec, "full", "--jobs", "1")
    # interrupted: SIGINT while the slow third run runs
    p = subprocess.Popen([exe, "sweep", spec, "-o", "cut", "--jobs", "1", "--quiet"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and p.poll() is None:
        if os.path.exists("cut.journal") and run_lines("cut.journal") >= 2:
            break
        time.sleep(0.01)
    p.send_signal(signal.SIGINT)
    p.communicate(timeout=60)
    print(f"interrupted: exit {p.returncode}, {run_lines('cut.journal')} runs journaled")
    # killed by the signal (the third run takes seconds; the first two a fraction of one)
    if p.returncode != -signal.SIGINT:
        sys.exit(f"the sweep was not interrupted by SIGINT (exit {p.returncode}): the third run is not slow enough")
    # the two quick runs were recorded, the slow one was not: a resume has work left
    if run_lines("cut.journal") != 2:
        sys.exit(f"{run_lines('cut.journal')} runs in the journal, expected the 2 before the slow one")
    # nothing is written before every run has finished
    if os.path.exists("cut.csv") or os.path.exists("cut.json"):
        sys.exit("an interrupted sweep left an output")
    out = sweep(exe, spec, "cut", "--jobs", "2", "--resume")
    # the resumed sweep took the two journaled runs and ran the other three
    if "5 runs (2 from the journal), 0 failed" not in out:
        sys.exit(f"the resumed sweep did not take the 2 journaled runs: {out}")
    sweep(exe, spec, "two", "--jobs", "2")
    ok = True
    for prefix in ("cut", "two"):
        if untimed_csv(f"{prefix}.csv") != untimed_csv("full.csv"):
            ok = False
            print(f"{prefix}.csv differs from full.csv (cpu_seconds aside)")
        if untimed_json(f"{prefix}.json") != untimed_json("full.json"):
            ok = False
            print(f"{prefix}.json differs from full.json (cpu_seconds aside)")
    if not ok:
        sys.exit(1)
    print("identical")


if __name__ == "__main__":
    main()
