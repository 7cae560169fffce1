#!/bin/bash
# A musclesim sweep as a Slurm job array: array task K of N runs shard K/N of the sweep, with
# --resume, so a task that was killed, preempted or timed out is simply submitted again and runs
# only the runs its shard's record lacks. Every task may write to the same --out-dir.
#
#   sbatch --array=1-N cluster/sweep.sbatch N MODEL.osim [musclesim sweep options] --out-dir DIR
#   sbatch --array=K   cluster/sweep.sbatch N ...the same arguments...       # task K again
#   musclesim sweep-merge DIR --out-dir DIR                                  # when all are done
#
# N (the shard count) is an argument, not taken from the array, so a resubmitted single task
# still knows the sweep's sharding. The app is $MUSCLESIM if set (sbatch passes the submitting
# shell's environment), else musclesim on PATH. Threads: the task's --cpus-per-task.
# Options below are defaults; those given to sbatch override them.
#SBATCH --job-name=musclesim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=musclesim-sweep-%A_%a.log
#SBATCH --requeue
set -euo pipefail

if (($# < 2)); then
    echo "usage: sbatch --array=1-N $0 N MODEL.osim [musclesim sweep options]" >&2
    exit 1
fi
shards="$1"
shift
if [[ -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
    echo "$0: not an array task: submit with sbatch --array=1-${shards}" >&2
    exit 1
fi
exec "${MUSCLESIM:-musclesim}" sweep "$@" --shard "${SLURM_ARRAY_TASK_ID}/${shards}" \
    --threads "${SLURM_CPUS_PER_TASK:-1}" --resume
