#!/bin/bash
# .ci/slurm/wait.sh JOBID[,JOBID...] [TIMEOUT_S] - wait until the jobs (array jobs: all tasks) have left
# the queue, polling every 0.5 s (sbatch --wait polls at 2 s, 8 s, then every 32 s), then exit 0
# only if every one of them ended COMPLETED. Needs the default MinJobAge=300: the final state of
# a job is read with scontrol (no accounting database, so no sacct).
set -uo pipefail
ids=$1; timeout=${2:-3600}
end=$(( $(date +%s) + timeout ))
while [ -n "$(squeue -h -j "$ids" -o %i 2>/dev/null)" ]; do
  [ "$(date +%s)" -ge "$end" ] && { echo "slurm wait: timeout, still queued: $(squeue -h -j "$ids" -o '%i %T %r' | tr '\n' ';')" >&2; exit 124; }
  sleep 0.5
done
rc=0
for j in ${ids//,/ }; do
  states=$(scontrol show job "$j" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort | uniq -c | tr -s ' \n' ' ')
  [ -z "$states" ] && { echo "slurm wait: job $j unknown (purged?)" >&2; rc=1; continue; }
  echo "slurm wait: job $j:$states" >&2
  echo "$states" | grep -qE '^ ?[0-9]+ COMPLETED ?$' || rc=1   # all tasks COMPLETED
done
exit $rc
