#!/usr/bin/env python3
"""A process of an MPI sweep that dies ends the job with a report; nothing
hangs, and the sweep resumes from its journal.

Runs tests/cli/data/sweep-resume.yaml (five runs, the third slow) with
--jobs 1 (the reference), then over 3 MPI processes; once two runs are in
the journal it kills process 1 (SIGKILL, as the kernel's out-of-memory
killer or a lost node would). mpirun must exit nonzero within 60 s, naming
the process and the signal, and leave no process behind; the journal keeps
the runs finished before; `--resume --jobs 2` then gives the reference's
outputs (cpu_seconds aside).

usage: mpi_rank_failure.py EXE MPIEXEC SPEC WORKDIR
"""
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_resume import run_lines, sweep, untimed_csv, untimed_json  # noqa: E402


def children(parent):
    """The processes whose parent is `parent`: {pid: environment}."""
    found = {}
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid != parent:
                continue
            with open(f"/proc/{name}/environ", "rb") as f:
                env = dict(v.split(b"=", 1) for v in f.read().split(b"\0") if b"=" in v)
            found[int(name)] = env
        except (OSError, ValueError, IndexError):
            continue
    return found


def main():
    exe, mpiexec, spec, work = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3]), sys.argv[4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chdir(work)
    sweep(exe, spec, "one", "--jobs", "1")
    command = [mpiexec, "--oversubscribe", "--allow-run-as-root", "-n", "3", exe, "sweep", spec, "-o", "mpi",
               "--mpi", "--quiet"]
    p = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and p.poll() is None:
        if os.path.exists("mpi.journal") and run_lines("mpi.journal") >= 2:
            break
        time.sleep(0.05)
    if p.poll() is not None:
        sys.exit(f"the MPI sweep ended (exit {p.returncode}) before it could be interrupted: {p.communicate()}")
    ranks = {int(env.get(b"OMPI_COMM_WORLD_RANK", b"-1")): pid for pid, env in children(p.pid).items()}
    if sorted(ranks) != [0, 1, 2]:
        p.kill()
        sys.exit(f"expected mpirun's three processes, ranks 0, 1, 2; found ranks {sorted(ranks)}")
    os.kill(ranks[1], signal.SIGKILL)
    killed_at = time.monotonic()
    try:
        out, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        sys.exit("mpirun hung for 60 s after process 1 was killed")
    print(f"process 1 (pid {ranks[1]}) killed; mpirun exited {p.returncode} after {time.monotonic() - killed_at:.1f} s")
    print(err.strip())
    if p.returncode == 0:
        sys.exit("mpirun exited 0 although a process was killed")
    if "rank 1" not in err or "signal 9" not in err:
        sys.exit("mpirun's message does not name process (rank) 1 and signal 9")
    left = [pid for pid in ranks.values() if os.path.exists(f"/proc/{pid}") and
            open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0] != "Z"]
    if left:
        sys.exit(f"processes of the killed job still run: {left}")
    kept = run_lines("mpi.journal")
    if kept < 2 or kept >= 5:
        sys.exit(f"{kept} runs in the journal after the kill, expected 2 to 4")
    if os.path.exists("mpi.csv") or os.path.exists("mpi.json"):
        sys.exit("the killed sweep wrote its outputs")
    out = sweep(exe, spec, "mpi", "--resume", "--jobs", "2")
    if f"5 runs ({kept} from the journal), 0 failed" not in out:
        sys.exit(f"the resumed sweep did not take the {kept} journaled runs: {out}")
    if untimed_csv("mpi.csv") != untimed_csv("one.csv") or untimed_json("mpi.json") != untimed_json("one.json"):
        sys.exit("the resumed outputs differ from --jobs 1's (cpu_seconds aside)")
    print("identical")


if __name__ == "__main__":
    main()
