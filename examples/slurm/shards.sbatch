#!/bin/bash
# One shard of a pdff study, as one task of a Slurm job array: task I of the array's N tasks runs
# `pdff COMMAND ARGS --shard I/N`, which computes its share of the study's sessions (and of the
# paper's ablation variants and sweep arms) into the --out folder every task shares. Submit it
# with submit.sh (which also queues the merge), or by hand:
#
#   sbatch --array=1-8 examples/slurm/shards.sbatch reproduce --out results --threads 2
#
# Give every task and the merge the same COMMAND ARGS (a shard of another study is refused).
# PDFF names the binary (default: pdff on PATH). Pass --threads equal to --cpus-per-task.
#SBATCH --job-name=pdff-shard
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?submit this script as a job array: sbatch --array=1-N ...}"
# The shard's number from 1, whatever the array's first index (--array=0-7 works too).
I=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
N=${SLURM_ARRAY_TASK_COUNT:?}
echo "pdff shard $I/$N (array job ${SLURM_ARRAY_JOB_ID:-?}, task $SLURM_ARRAY_TASK_ID) on $(hostname)"
exec "${PDFF:-pdff}" "$@" --shard "$I/$N"
