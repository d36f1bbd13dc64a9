#!/bin/bash
# submit.sh N COMMAND ARGS... - run a pdff study (reproduce, paper, ablate or sweep) as a Slurm job
# array of N shards plus a merge job that starts when every shard has succeeded:
#
#   examples/slurm/submit.sh 8 reproduce --out results --no-timings
#   examples/slurm/submit.sh 16 paper --out paper_results
#
# Prints the array's and the merge's job ids ("ARRAY MERGE"). Every job runs in the current
# folder with the current environment (sbatch's defaults), so relative paths (--urdf, --out)
# mean the same in every job. Environment:
#   PDFF         the pdff binary (default: pdff on PATH)
#   PDFF_LOGS    folder of the jobs' output files (default: slurm-logs)
#   SBATCH_ARGS  more sbatch options for both jobs, e.g. "--partition=long --time=1:00:00"
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
N=${1:?usage: submit.sh N COMMAND ARGS...}
shift
case "$N" in '' | *[!0-9]* | 0) echo "submit.sh: N must be a whole number >= 1, got '$N'" >&2; exit 2;; esac
[ $# -ge 1 ] || { echo "usage: submit.sh N COMMAND ARGS..." >&2; exit 2; }
LOGS=${PDFF_LOGS:-slurm-logs}
mkdir -p "$LOGS"
# shellcheck disable=SC2086
A=$(sbatch --parsable ${SBATCH_ARGS:-} --array="1-$N" -o "$LOGS/shard_%A_%a.out" \
  "$HERE/shards.sbatch" "$@")
A=${A%%;*}
# shellcheck disable=SC2086
M=$(sbatch --parsable ${SBATCH_ARGS:-} --dependency="afterok:$A" -o "$LOGS/merge_%j.out" \
  "$HERE/merge.sbatch" "$@")
M=${M%%;*}
echo "$A $M"
