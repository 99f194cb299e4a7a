#!/usr/bin/env python3
"""tetherbench sweep --mpi under mpirun gives what --jobs 1 gives.

Runs tests/cli/data/sweep-resume.yaml (five runs) with --jobs 1 (the
reference) and over 3 MPI processes (rank 0 hands out the runs, ranks 1 and 2
run them); then resumes under MPI from a journal cut to its first two runs,
and from the complete journal. The CSV and JSON outputs must be identical to
the reference's apart from the cpu_seconds values.

usage: sweep_mpi.py EXE MPIEXEC SPEC WORKDIR
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_resume import run_lines, sweep, untimed_csv, untimed_json  # noqa: E402


def mpi_sweep(exe, mpiexec, spec, prefix, *args):
    command = [mpiexec, "--oversubscribe", "--allow-run-as-root", "-n", "3", exe, "sweep", spec, "-o", prefix,
               "--mpi", "--quiet", *args]
    p = subprocess.run(command, capture_output=True, text=True, timeout=300)
    print(f"mpirun -n 3 ... sweep -o {prefix} --mpi {' '.join(args)}: exit {p.returncode}: {p.stdout.strip()} "
          f"{p.stderr.strip()}")
    if p.returncode != 0:
        sys.exit(f"the MPI sweep failed (exit {p.returncode}): {p.stderr}")
    return p.stdout


def same(prefix):
    ok = untimed_csv(f"{prefix}.csv") == untimed_csv("one.csv") and \
        untimed_json(f"{prefix}.json") == untimed_json("one.json")
    if not ok:
        sys.exit(f"{prefix}.csv or {prefix}.json differs from --jobs 1's (cpu_seconds aside)")


def main():
    exe, mpiexec, spec, work = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3]), sys.argv[4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chdir(work)
    sweep(exe, spec, "one", "--jobs", "1")
    out = mpi_sweep(exe, mpiexec, spec, "mpi")
    # rank 0 alone prints the summary: every run ran, none failed
    if out.count("sweep resume: 5 runs, 0 failed: mpi.csv, mpi.json") != 1:
        sys.exit(f"not one summary of 5 runs from rank 0: {out}")
    same("mpi")
    # every run was journaled by rank 0
    if run_lines("mpi.journal") != 5:
        sys.exit(f"{run_lines('mpi.journal')} runs in the journal, expected 5")
    with open("mpi.journal") as f:
        lines = f.readlines()
    with open("mpi.journal", "w") as f:
        f.writelines(lines[:3])
    out = mpi_sweep(exe, mpiexec, spec, "mpi", "--resume")
    # the two runs kept in the journal were not run again
    if "5 runs (2 from the journal), 0 failed" not in out:
        sys.exit(f"the resumed MPI sweep did not take the 2 journaled runs: {out}")
    same("mpi")
    out = mpi_sweep(exe, mpiexec, spec, "mpi", "--resume")
    # a finished sweep resumed runs nothing
    if "5 runs (5 from the journal), 0 failed" not in out:
        sys.exit(f"the finished MPI sweep was run again: {out}")
    same("mpi")
    print("identical")


if __name__ == "__main__":
    main()
