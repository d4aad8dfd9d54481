#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine, for celkit's Slurm tests and for trying
# `celkit library submit --slurm` (README, "Archive scale").
#
#   scripts/slurm-cluster.sh start [DIR]   installs slurm-wlm and munge if missing, writes a one-node
#                                          slurm.conf (this host, linuxproc process tracking, no
#                                          cgroups) in DIR, starts munged, slurmctld and slurmd, and
#                                          waits until the node takes jobs
#   scripts/slurm-cluster.sh stop [DIR]    stops the three daemons
#   scripts/slurm-cluster.sh env [DIR]     prints the exports that point Slurm's commands at it
#
# DIR defaults to /tmp/celkit-slurm. Everything the cluster keeps (config, munge key and socket,
# spool, state, logs) lives there, so it touches nothing in /etc. Run as root. The ports are
# 6817/6818 unless CELKIT_SLURM_PORT gives the controller's (the node's is the next one).
set -euo pipefail
command=${1:-}
dir=${2:-/tmp/celkit-slurm}
port=${CELKIT_SLURM_PORT:-6817}

exports() {
  echo "export SLURM_CONF=$dir/slurm.conf"
}

install_packages() {
  . "$(dirname "$0")/install-missing.sh"
  install_missing slurm-cluster slurm-wlm munge
}

write_config() {
  mkdir -p "$dir"/{munge,spool,state,log}
  chmod 700 "$dir/munge"
  if [ ! -s "$dir/munge/munge.key" ]; then
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    chmod 400 "$dir/munge/munge.key"
  fi
  local cpus memory
  cpus=$(nproc)
  memory=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
  cat > "$dir/slurm.conf" <<CONF
# One node, this machine, written by celkit's scripts/slurm-cluster.sh.
ClusterName=celkit
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=600
SlurmdTimeout=60
NodeName=localhost NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=celkit Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
}

stop_daemon() {  # pid file
  [ -s "$1" ] || return 0
  local pid
  pid=$(cat "$1")
  kill "$pid" 2>/dev/null || true
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null || true
  rm -f "$1"
}

stop() {
  stop_daemon "$dir/slurmd.pid"
  stop_daemon "$dir/slurmctld.pid"
  stop_daemon "$dir/munge/munged.pid"
}

start() {
  install_packages
  stop
  write_config
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed"
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -i
  slurmd -N localhost
  for _ in $(seq 150); do
    if sinfo -h -N -o '%t' 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then
      echo "slurm-cluster: up in $dir ($(nproc) CPUs); $(exports)"
      return 0
    fi
    sleep 0.2
  done
  echo "slurm-cluster: the node did not come up; logs in $dir/log" >&2
  sinfo -N >&2 || true
  return 1
}

case "$command" in
  start) start ;;
  stop) stop ;;
  env) exports ;;
  *) echo "usage: $0 start|stop|env [DIR]" >&2; exit 2 ;;
esac
