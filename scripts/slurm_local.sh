#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for trying profiles/slurm (tests/test_slurm.py).
#
#   scripts/slurm_local.sh start    # install Debian's slurm-wlm + munge if missing, start it
#   scripts/slurm_local.sh env      # prints `export SLURM_CONF=...` for sbatch/squeue/scancel
#   scripts/slurm_local.sh stop     # cancel its jobs, stop its daemons (recorded PIDs)
#
# Everything lives in one state directory ($PEDA_SLURM_DIR, default /tmp/peda-slurm): its own
# slurm.conf, munge key and socket, spool, logs and PID files; the packages' own services are
# not used. The one thing outside it is /etc/slurm/slurm.conf, a link to its slurm.conf while
# the cluster runs: the srun inside each job (snakemake-executor-plugin-slurm-jobstep) drops
# $SLURM_CONF and reads the default path. An existing /etc/slurm/slurm.conf (a real SLURM
# installation) is never replaced: start refuses instead.
# Localhost only. Accounting is off (no slurmdbd/database: fewer packages, faster start);
# Snakemake follows jobs with `squeue` (profiles/slurm), and SLURM's job-completion log
# ($PEDA_SLURM_DIR/jobcomp.log) records every job that ran, for the test to check.
# The node has this machine's cores and 90% of its memory; the partition's time limit is 24 h,
# a common site limit, so requests the profile makes are checked against one.
# Needs root, and Debian's package mirror when the packages are missing; a one-line error
# (exit status 2) says which is missing.
set -euo pipefail

STATE=${PEDA_SLURM_DIR:-/tmp/peda-slurm}
CTLD_PORT=${PEDA_SLURM_CTLD_PORT:-6817}
SLURMD_PORT=${PEDA_SLURM_SLURMD_PORT:-6818}
PACKAGES=(slurm-wlm munge)
DAEMONS=(slurmd slurmctld munged)     # stop order
ETC_CONF=/etc/slurm/slurm.conf

die() { echo "slurm_local.sh: $*" >&2; exit 2; }

have_binaries() {
  for b in munged slurmctld slurmd sbatch squeue scancel scontrol; do
    PATH=$PATH:/usr/sbin command -v "$b" >/dev/null 2>&1 || return 1
  done
}

install_packages() {
  have_binaries && return 0
  command -v apt-get >/dev/null 2>&1 || die "SLURM is not installed and there is no apt-get (Debian/Ubuntu) to install ${PACKAGES[*]}"
  # The packages' services would start their own munged/slurmd on install; this cluster runs
  # its own daemons, so forbid service starts for the duration of the install.
  local policy=/usr/sbin/policy-rc.d created=0
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\nexit 101\n' > "$policy"; chmod +x "$policy"; created=1
  fi
  local rc=0
  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
      --no-install-recommends "${PACKAGES[@]}"; } >"$STATE/apt.log" 2>&1 || rc=$?
  [ "$created" = 1 ] && rm -f "$policy"
  [ "$rc" = 0 ] || die "apt-get install ${PACKAGES[*]} failed (see $STATE/apt.log)"
  have_binaries || die "installed ${PACKAGES[*]} but a SLURM/munge program is still missing"
}

pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

write_conf() {
  local host cpus mem_mb user
  host=$(hostname -s)
  # the cores this machine lets us use (nproc alone would follow $OMP_NUM_THREADS)
  cpus=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)
  mem_mb=$(awk '/^MemTotal:/ {printf "%d", $2 / 1024 * 0.9}' /proc/meminfo)
  user=$(id -un)
  cat > "$STATE/slurm.conf.tmp" <<EOF
# Written by scripts/slurm_local.sh: a one-node cluster on localhost.
ClusterName=peda-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$STATE/munge/munge.socket
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/slurmd
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$STATE/jobcomp.log
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
# a job that names no memory gets this much, not the whole node
DefMemPerCPU=1000
ReturnToService=2
# squeue shows a finished job this long; Snakemake's squeue status check relies on it.
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=24:00:00 State=UP
EOF
  mv "$STATE/slurm.conf.tmp" "$STATE/slurm.conf"
}

start() {
  [ "$(id -u)" = 0 ] || die "needs root (it may install ${PACKAGES[*]} and links $ETC_CONF)"
  mkdir -p "$STATE"
  chmod 755 "$STATE"
  install_packages
  export PATH=$PATH:/usr/sbin
  for d in "${DAEMONS[@]}"; do
    pid_alive "$STATE/$d.pid" && die "already running ($d, PID $(cat "$STATE/$d.pid")); run: $0 stop"
  done
  mkdir -p "$STATE/munge" "$STATE/ctld" "$STATE/slurmd"
  chmod 755 "$STATE/munge"
  if [ ! -s "$STATE/munge.key" ]; then
    (umask 077; dd if=/dev/urandom of="$STATE/munge.key.tmp" bs=1024 count=1 status=none)
    mv "$STATE/munge.key.tmp" "$STATE/munge.key"
  fi
  write_conf
  if [ -L "$ETC_CONF" ] && [ "$(readlink "$ETC_CONF")" = "$STATE/slurm.conf" ]; then
    :
  elif [ -e "$ETC_CONF" ] || [ -L "$ETC_CONF" ]; then
    die "$ETC_CONF exists (another SLURM installation or cluster?); not replacing it"
  else
    mkdir -p "$(dirname "$ETC_CONF")" && ln -s "$STATE/slurm.conf" "$ETC_CONF" \
      || die "cannot link $ETC_CONF to $STATE/slurm.conf (needs root)"
  fi
  : > "$STATE/jobcomp.log"
  munged --socket="$STATE/munge/munge.socket" --key-file="$STATE/munge.key" \
    --pid-file="$STATE/munged.pid" --log-file="$STATE/munged.log" \
    --seed-file="$STATE/munge.seed" ${PEDA_MUNGED_FORCE:+--force} \
    || die "munged did not start (see $STATE/munged.log)"
  export SLURM_CONF=$STATE/slurm.conf
  # -c: a clean state (no jobs or node states left from an earlier run of this script)
  slurmctld -c -f "$SLURM_CONF" || die "slurmctld did not start (see $STATE/slurmctld.log)"
  slurmd -f "$SLURM_CONF" || die "slurmd did not start (see $STATE/slurmd.log)"
  local i
  for i in $(seq 1 100); do
    if sinfo -h -o '%T' 2>/dev/null | grep -qx idle; then
      echo "SLURM up: $(sinfo -h -o '%D node, %c CPUs, %m MB, partition %P, limit %l')"
      echo "export SLURM_CONF=$SLURM_CONF"
      return 0
    fi
    sleep 0.2
  done
  die "the node did not become idle in 20 s: $(sinfo -h -o '%T %E' 2>&1) (logs in $STATE)"
}

stop() {
  export PATH=$PATH:/usr/sbin SLURM_CONF=$STATE/slurm.conf
  if pid_alive "$STATE/slurmctld.pid"; then
    scancel --user "$(id -un)" 2>/dev/null || true
  fi
  local d pid i
  for d in "${DAEMONS[@]}"; do
    pid_alive "$STATE/$d.pid" || { rm -f "$STATE/$d.pid"; continue; }
    pid=$(cat "$STATE/$d.pid")
    kill "$pid"
    for i in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && { echo "$d (PID $pid) ignored SIGTERM; killing it" >&2; kill -9 "$pid"; }
    rm -f "$STATE/$d.pid"
  done
  if [ -L "$ETC_CONF" ] && [ "$(readlink "$ETC_CONF")" = "$STATE/slurm.conf" ]; then
    rm -f "$ETC_CONF"
  fi
  echo "SLURM stopped"
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  env) echo "export SLURM_CONF=$STATE/slurm.conf" ;;
  *) echo "usage: $0 start|stop|env" >&2; exit 2 ;;
esac
