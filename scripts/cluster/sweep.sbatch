#!/bin/bash
# A tetherbench sweep over the nodes of a Slurm allocation (docs/sweeps.md,
# "Over MPI"). Submit from a directory on a file system every node sees:
#
#   sbatch --nodes=4 --ntasks-per-node=16 scripts/cluster/sweep.sbatch SPEC.yaml PREFIX
#
# One MPI process per task: process 0 hands out the runs and writes
# PREFIX.csv, PREFIX.json and the journal PREFIX.journal; the others run one
# run at a time. A job stopped by its time limit (or a node lost) leaves the
# journal: submitting the same command again resumes (--resume skips the
# runs journaled, and starts afresh when there is no journal yet).
#SBATCH --job-name=tetherbench-sweep
#SBATCH --time=04:00:00
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%j.log
set -euo pipefail
spec=${1:?usage: sbatch [options] sweep.sbatch SPEC.yaml PREFIX}
prefix=${2:?usage: sbatch [options] sweep.sbatch SPEC.yaml PREFIX}
# a -DTB_MPI=ON build of tetherbench, on PATH or named here
tetherbench=${TETHERBENCH:-tetherbench}
resume=
if [ -e "$prefix.journal" ]; then resume=--resume; fi
# srun starts the tasks (Slurm's PMI); with OpenMPI built without it, use
# `mpirun tetherbench ...`, which reads the allocation from Slurm itself.
srun "$tetherbench" sweep "$spec" -o "$prefix" --mpi --quiet $resume
