#!/bin/bash
# .ci/slurm/start.sh - start a throw-away single-node Slurm cluster (munged, slurmctld, slurmd)
# for the Slurm test of pdff's sharded studies (tests/cli/slurm.rs), on a Debian machine or
# container where we are root and there is no systemd. Adapted from the single-node setup
# tested on the project's build machine (Debian 12, Slurm 22.05, no cgroups, no accounting).
#
# Writes the cluster's own $SLURM_CI_DIR/slurm.conf (one node = this host, partition "debug";
# nothing under /etc/slurm is touched: every Slurm command meant for this cluster needs
# SLURM_CONF=$SLURM_CI_DIR/slurm.conf, which .ci/run exports), keeps the cluster's state and
# logs under $SLURM_CI_DIR, records the PID of every daemon it starts in $SLURM_CI_DIR/pids
# (.ci/slurm/stop.sh kills exactly those), and returns once the node is idle.
# If a Slurm controller already answers (through the caller's SLURM_CONF or the system's
# configuration), it is used as it is: nothing is started or recorded, and no
# $SLURM_CI_DIR/slurm.conf is left for .ci/run to point at.
# The packages (slurm-wlm, munge) must be installed: .ci/run installs them when missing.
#
#   SLURM_CI_DIR    state/log folder            (default $TMPDIR/pdff-ci-slurm, TMPDIR defaulting
#                                                to /tmp; wiped on start)
#   SLURM_CI_CPUS   CPUs to give the node        (default: what `slurmd -C` detects)
#   SLURM_CI_WAIT   seconds to wait for "idle"   (default 60)
set -euo pipefail

D=${SLURM_CI_DIR:-${TMPDIR:-/tmp}/pdff-ci-slurm}
WAIT=${SLURM_CI_WAIT:-60}
H=$(hostname -s)

HERE=$(cd "$(dirname "$0")" && pwd)
STARTED=0
log() { echo "slurm start: $*" >&2; }
# alive NAME PID: that program runs with that PID and is no zombie (PID 1 here may be slow to reap)
alive() { [ "$(cat "/proc/$2/comm" 2>/dev/null)" = "$1" ] &&
          [ "$(awk '{print $3}' "/proc/$2/stat" 2>/dev/null)" != Z ]; }
die() {
  log "ERROR: $*"
  for f in "$D"/log/*.log; do [ -f "$f" ] && { echo "== $f" >&2; tail -n 20 "$f" >&2; }; done
  # stop what this run started (PIDs in $D/pids), so a failed start leaves nothing behind
  [ "$STARTED" = 1 ] && SLURM_CI_DIR="$D" SLURM_CI_KEEP_STATE=1 "$HERE/stop.sh"
  exit 1
}

# 1. packages, and a cluster that is up already -----------------------------------------------
for p in slurmctld slurmd sbatch munged; do
  command -v $p >/dev/null || { log "ERROR: $p is not installed (apt-get install slurm-wlm munge)"; exit 1; }
done
if scontrol ping 2>/dev/null | grep -q 'is UP'; then
  log "a Slurm controller answers already (${SLURM_CONF:-the system configuration}): using it, starting nothing"
  [ "${SLURM_CONF:-}" = "$D/slurm.conf" ] || rm -f "$D/slurm.conf"
  exit 0
fi

# 2. fresh state folder --------------------------------------------------------------------
if [ -s "$D/pids" ]; then
  while read -r name pid; do
    alive "$name" "$pid" && die "$name ($pid) from $D/pids is still running: run .ci/slurm/stop.sh first"
  done < "$D/pids"
  log "stale $D/pids (none of its daemons runs): starting afresh"
fi
rm -rf "$D"
mkdir -p "$D/ctld" "$D/d" "$D/log"
: > "$D/pids"
STARTED=1

# 3. munge ---------------------------------------------------------------------------------
# The Debian munge package creates /etc/munge/munge.key at install; make one if it is missing.
if [ ! -s /etc/munge/munge.key ]; then
  mkdir -p /etc/munge
  mungekey --create --keyfile=/etc/munge/munge.key 2>/dev/null ||
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
fi
chown munge:munge /etc/munge /etc/munge/munge.key
chmod 700 /etc/munge
chmod 400 /etc/munge/munge.key
# dirs that systemd's RuntimeDirectory= would normally create
mkdir -p /run/munge /var/lib/munge /var/log/munge
chown munge:munge /run/munge /var/lib/munge /var/log/munge
chmod 755 /run/munge

# (look at the pid file first: after a crash, munge -n needs ~2 s to give up on a stale socket)
mpid=$(cat /run/munge/munged.pid 2>/dev/null || true)
if [ -n "$mpid" ] && alive munged "$mpid" &&
   munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
  log "munged already running and working: reusing it (not recorded, will not be stopped)"
else
  # munged forks itself and writes /run/munge/munged.pid. As root it refuses to start
  # ("Logfile is insecure ... should be owned by UID 0") unless --force, so run it as munge.
  runuser -u munge -- /usr/sbin/munged
  for _ in $(seq 50); do
    munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1 && break
    sleep 0.1
  done
  munge -n </dev/null | unmunge >/dev/null || die "munged does not answer"
  echo "munged $(cat /run/munge/munged.pid)" >> "$D/pids"
fi

# 4. slurm.conf ----------------------------------------------------------------------------
# Node line as slurmd detects the hardware (CPUs, sockets, cores, RealMemory), so slurmd never
# drains the node for a mismatch. NodeAddr=127.0.0.1 avoids any dependence on DNS.
NODE=$(slurmd -C | head -n 1)                        # NodeName=<host> CPUs=2 Boards=1 ...
case "$NODE" in "NodeName=$H "*) ;; *) die "unexpected 'slurmd -C' output: $NODE";; esac
EXTRA=""
if [ -n "${SLURM_CI_CPUS:-}" ]; then
  NODE="NodeName=$H CPUs=$SLURM_CI_CPUS $(echo "$NODE" | grep -o 'RealMemory=[0-9]*')"
  # trust slurm.conf, not the hardware: allows more CPUs than the machine has (no INVAL/DRAIN)
  EXTRA="SlurmdParameters=config_overrides"
fi
export SLURM_CONF="$D/slurm.conf"
cat > "$SLURM_CONF" <<EOF
# single-node CI cluster, written by pdff's .ci/slurm/start.sh
ClusterName=ci
SlurmctldHost=$H(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
# no cgroups, no database
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
# a job whose dependency can never be met (e.g. afterok on a failed shard) is cancelled
# instead of pending forever
DependencyParameters=kill_invalid_depend
MailProg=/bin/true
StateSaveLocation=$D/ctld
SlurmdSpoolDir=$D/d
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
$EXTRA
$NODE NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=$H Default=YES MaxTime=INFINITE State=UP
EOF

# 5. daemons -------------------------------------------------------------------------------
# -D = stay in the foreground, so $! is the daemon itself.
nohup slurmctld -D -f "$SLURM_CONF" </dev/null >> "$D/log/slurmctld.out" 2>&1 &
echo "slurmctld $!" >> "$D/pids"
for _ in $(seq $((WAIT * 10))); do
  scontrol ping 2>/dev/null | grep -q 'is UP' && break
  alive slurmctld "$(awk '$1=="slurmctld"{print $2}' "$D/pids")" || die "slurmctld exited"
  sleep 0.1
done
scontrol ping | grep -q 'is UP' || die "slurmctld does not answer"

nohup slurmd -D -f "$SLURM_CONF" -N "$H" </dev/null >> "$D/log/slurmd.out" 2>&1 &
echo "slurmd $!" >> "$D/pids"
for _ in $(seq $((WAIT * 10))); do
  st=$(sinfo -h -n "$H" -o %T 2>/dev/null || true)
  [ "$st" = idle ] && break
  case "$st" in inval*|drain*|down*|fail*) [ -n "$(sinfo -h -n "$H" -o %E)" ] && break;; esac
  alive slurmd "$(awk '$1=="slurmd"{print $2}' "$D/pids")" || die "slurmd exited"
  sleep 0.1
done
[ "$(sinfo -h -n "$H" -o %T)" = idle ] || die "node $H not idle: $(sinfo -h -n "$H" -o '%T %E')"

log "up: $(sinfo -h -o '%P %a %D %T %N %c'), pids: $(tr '\n' ' ' < "$D/pids"), SLURM_CONF=$SLURM_CONF"
