#!/bin/bash
# .ci/slurm/stop.sh - stop the cluster that .ci/slurm/start.sh started: cancel all jobs, then kill
# exactly the daemons whose PIDs start.sh recorded in $SLURM_CI_DIR/pids (newest first: slurmd,
# slurmctld, munged). A cluster start.sh found running (nothing recorded) is left alone. Leaves
# the packages and the logs in place (and start.sh's slurm.conf with SLURM_CI_KEEP_STATE=1).
#   SLURM_CI_DIR   same folder as for start.sh (default $TMPDIR/pdff-ci-slurm, TMPDIR defaulting to /tmp)
#   SLURM_CI_KEEP_STATE=1   keep $SLURM_CI_DIR/{ctld,d,slurm.conf} (default: removed)
set -uo pipefail

D=${SLURM_CI_DIR:-${TMPDIR:-/tmp}/pdff-ci-slurm}
log() { echo "slurm stop: $*" >&2; }

if [ ! -s "$D/pids" ]; then log "nothing recorded in $D/pids: nothing to stop"; exit 0; fi
# the cluster start.sh started answers through its own configuration
[ -f "$D/slurm.conf" ] && export SLURM_CONF="$D/slurm.conf"

# 1. cancel jobs while the daemons are still up, so that no slurmstepd/job process is
#    left behind (slurmstepd outlives slurmd), and wait until the queue is empty.
if grep -q '^slurmctld ' "$D/pids" && scontrol ping 2>/dev/null | grep -q 'is UP'; then
  jobs=$(squeue -h -o %F 2>/dev/null | sort -u)
  [ -n "$jobs" ] && scancel $jobs 2>/dev/null
  for _ in $(seq 150); do
    [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
    sleep 0.2
  done
  [ -n "$(squeue -h -o %i 2>/dev/null)" ] && log "warning: jobs still listed: $(squeue -h -o '%i %T' | tr '\n' ' ')"
fi

# 2. kill recorded daemons, newest first; check the PID still is that program first.
# alive NAME PID: the process exists, is that program, and is not a zombie (a daemon whose
# parent is PID 1 can stay a zombie for a while when PID 1 is not a real init)
alive() { [ "$(cat "/proc/$2/comm" 2>/dev/null)" = "$1" ] &&
          [ "$(awk '{print $3}' "/proc/$2/stat" 2>/dev/null)" != Z ]; }

tac "$D/pids" | while read -r name pid; do
  if ! alive "$name" "$pid"; then log "$name ($pid) not running"; continue; fi
  kill -TERM "$pid"
  for _ in $(seq 100); do alive "$name" "$pid" || break; sleep 0.1; done
  if alive "$name" "$pid"; then
    log "$name ($pid) ignored SIGTERM for 10 s: SIGKILL"; kill -KILL "$pid" 2>/dev/null
  fi
  log "stopped $name ($pid) at $(date +%T.%N | cut -c1-12)"
done

rm -f "$D/pids"
[ "${SLURM_CI_KEEP_STATE:-0}" = 1 ] || rm -rf "$D/ctld" "$D/d" "$D/slurm.conf"
exit 0
