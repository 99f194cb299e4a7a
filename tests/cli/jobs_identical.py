#!/usr/bin/env python3
"""Runs a tetherbench command with --jobs 1, 2 and 3 and checks that what it
prints is the same whatever the number of worker threads: the same exit
status, the same standard output once the timing fields are taken out (JSON:
"cpu_seconds"; text: the suite's "(... CPU s, ... s wall)"), and the same
messages on standard error (in the same order; for converge, whose "N = ..."
lines come in the order the runs start, the same lines in any order).

usage: jobs_identical.py EXE DIR COMMAND ARGS...   (DIR: the working directory)
"""
import json
import re
import subprocess
import sys


def strip_timing(value):
    if isinstance(value, dict):
        return {k: strip_timing(v) for k, v in value.items() if k != "cpu_seconds"}
    if isinstance(value, list):
        return [strip_timing(v) for v in value]
    return value


def normalise(command, out, err, json_output):
    if json_output:
        out = json.dumps(strip_timing(json.loads(out)), sort_keys=False)
    else:
        out = re.sub(r"\([0-9.]+ CPU s, [0-9.]+ s wall\)", "(TIME)", out)
    if command == "converge":
        err = "\n".join(sorted(err.splitlines()))
    return out, err


def main():
    exe, cwd, command, args = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    json_output = "--json" in args
    results = {}
    for jobs in (1, 2, 3):
        p = subprocess.run([exe, command, *args, "--jobs", str(jobs)], cwd=cwd, capture_output=True, text=True,
                           timeout=600)
        results[jobs] = (p.returncode, *normalise(command, p.stdout, p.stderr, json_output))
        print(f"--jobs {jobs}: exit {p.returncode}, {len(p.stdout)} bytes out, {len(p.stderr)} bytes err")
    base = results[1]
    if not base[1].strip():
        sys.exit("--jobs 1 printed nothing on standard output")
    ok = True
    for jobs in (2, 3):
        for what, a, b in zip(("exit status", "standard output", "standard error"), base, results[jobs]):
            if a != b:
                ok = False
                print(f"--jobs {jobs}: the {what} differs from --jobs 1:\n--- jobs 1:\n{a}\n--- jobs {jobs}:\n{b}")
    if not ok:
        sys.exit(1)
    print("identical")


if __name__ == "__main__":
    main()
