#!/bin/bash
# The merge of a sharded pdff study: `pdff COMMAND ARGS --resume` reads every session the shards
# stored in --out (computing any that is missing) and writes the reports, byte for byte those of
# an unsharded run. Queue it after the array with --dependency=afterok:ARRAY_JOB_ID (submit.sh
# does): with DependencyParameters=kill_invalid_depend a failed shard cancels it.
#SBATCH --job-name=pdff-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
echo "pdff merge (job ${SLURM_JOB_ID:-?}) on $(hostname)"
exec "${PDFF:-pdff}" "$@" --resume
