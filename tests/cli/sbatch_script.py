#!/usr/bin/env python3
"""scripts/cluster/sweep.sbatch does what docs/sweeps.md says, run as Slurm
would run it, with `srun` standing for `mpirun -n 3` (no Slurm here).

The first submission makes the outputs of --jobs 1 (cpu_seconds aside);
with a journal cut to two runs, the same submission resumes (3 runs run,
2 from the journal) and makes them again.

usage: sbatch_script.py EXE MPIEXEC SCRIPT SPEC WORKDIR
"""
import os
import shutil
import stat
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_resume import sweep, untimed_csv, untimed_json  # noqa: E402


def submit(script, spec, exe, env):
    p = subprocess.run(["bash", script, spec, "mpi"], capture_output=True, text=True, env=env, timeout=300)
    print(f"sweep.sbatch: exit {p.returncode}: {p.stdout.strip()} {p.stderr.strip()[-300:]}")
    if p.returncode:
        sys.exit("the batch script failed")
    if untimed_csv("mpi.csv") != untimed_csv("one.csv") or untimed_json("mpi.json") != untimed_json("one.json"):
        sys.exit("the batch script's outputs differ from --jobs 1's (cpu_seconds aside)")
    return p.stdout


def main():
    exe, mpiexec, script, spec, work = sys.argv[1:6]
    script, spec = os.path.abspath(script), os.path.abspath(spec)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "bin"))
    os.chdir(work)
    srun = os.path.join(work, "bin", "srun")
    with open(srun, "w") as f:
        f.write(f'#!/bin/sh\nexec "{mpiexec}" --oversubscribe --allow-run-as-root -n 3 "$@"\n')
    os.chmod(srun, stat.S_IRWXU)
    env = dict(os.environ, PATH=f"{os.path.join(work, 'bin')}:{os.environ['PATH']}", TETHERBENCH=exe)
    sweep(exe, spec, "one", "--jobs", "1")
    out = submit(script, spec, exe, env)
    if "5 runs, 0 failed" not in out:
        sys.exit(f"the first submission did not run the 5 runs: {out}")
    with open("mpi.journal") as f:
        lines = f.readlines()
    with open("mpi.journal", "w") as f:
        f.writelines(lines[:3])  # the header and two runs: as a time limit would leave it
    out = submit(script, spec, exe, env)
    if "5 runs (2 from the journal), 0 failed" not in out:
        sys.exit(f"the second submission did not resume from the journal: {out}")
    print("identical")


if __name__ == "__main__":
    main()
