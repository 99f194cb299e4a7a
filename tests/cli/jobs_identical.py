#!/usr/bin/env python3
"""Runs a tetherbench command with --jobs 1, 2 and 3 and checks that what it
prints is the same whatever the number of worker threads: the same exit
status, the same standard output once the timing fields are taken out (JSON:
"cpu_seconds"; text: the suite's "(... CPU s, ... s wall)"), and the same
messages on standard error (in the same order; for converge, whose "N = ..."
lines come in the order the runs start, the same lines in any order).

With --mpiexec MPIEXEC first, it compares --jobs 1 with the same command
under MPI instead: `MPIEXEC -n 2` and `-n 3` with --mpi (process 0 hands
out the runs and prints; one or two processes run them).

usage: jobs_identical.py [--mpiexec MPIEXEC] EXE DIR COMMAND ARGS...   (DIR: the working directory)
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


def without_mpirun_notes(err):
    """Standard error without mpirun's own notes: the blocks between lines
    of dashes it prints when a process exits with a nonzero status."""
    kept, inside = [], False
    for line in err.splitlines(keepends=True):
        if re.fullmatch(r"-{20,}\n?", line):
            inside = not inside
        elif not inside:
            kept.append(line)
    return "".join(kept)


def normalise(command, out, err, json_output, mpi):
    if mpi:
        err = without_mpirun_notes(err)
    if json_output:
        out = json.dumps(strip_timing(json.loads(out)), sort_keys=False)
    else:
        out = re.sub(r"\([0-9.]+ CPU s, [0-9.]+ s wall\)", "(TIME)", out)
    if command == "converge":
        err = "\n".join(sorted(err.splitlines()))
    return out, err


def main():
    argv = sys.argv[1:]
    mpiexec = None
    if argv[:1] == ["--mpiexec"]:
        mpiexec, argv = argv[1], argv[2:]
    exe, cwd, command, args = argv[0], argv[1], argv[2], argv[3:]
    json_output = "--json" in args
    if mpiexec:
        ways = {"--jobs 1": [exe, command, *args, "--jobs", "1"]}
        for n in (2, 3):
            ways[f"-n {n} --mpi"] = [mpiexec, "--oversubscribe", "--allow-run-as-root", "-n", str(n), exe, command,
                                     *args, "--mpi"]
    else:
        ways = {f"--jobs {jobs}": [exe, command, *args, "--jobs", str(jobs)] for jobs in (1, 2, 3)}
    results = {}
    for name, line in ways.items():
        p = subprocess.run(line, cwd=cwd, capture_output=True, text=True, timeout=600)
        results[name] = (p.returncode, *normalise(command, p.stdout, p.stderr, json_output, "--mpi" in line))
        print(f"{name}: exit {p.returncode}, {len(p.stdout)} bytes out, {len(p.stderr)} bytes err")
    names = list(ways)
    base = results[names[0]]
    if not base[1].strip():
        sys.exit(f"{names[0]} printed nothing on standard output")
    ok = True
    for name in names[1:]:
        for what, a, b in zip(("exit status", "standard output", "standard error"), base, results[name]):
            if a != b:
                ok = False
                print(f"{name}: the {what} differs from {names[0]}:\n--- {names[0]}:\n{a}\n--- {name}:\n{b}")
    if not ok:
        sys.exit(1)
    print("identical")


if __name__ == "__main__":
    main()
