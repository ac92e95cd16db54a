#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for the cluster test (test_cluster.sh): munge,
# slurmctld and slurmd from Debian's packages, run as root without systemd, everything in
# DIR (key, socket, configuration, state, logs, process ids); no system file is touched.
#   one_node_slurm.sh start DIR   starts the daemons, waits until the node is idle, and writes
#                                 DIR/env (source it: SLURM_CONF for sbatch, squeue, ...)
#   one_node_slurm.sh stop DIR    stops them by the process ids in DIR
# A daemon that fails to start is an error that says which and shows the end of its log.
set -euo pipefail
command=${1:?usage: one_node_slurm.sh start|stop DIR}
dir=${2:?usage: one_node_slurm.sh start|stop DIR}

stop() {
  local name pid
  for name in slurmd slurmctld munged; do
    [ -f "$dir/$name.pid" ] || continue
    pid=$(cat "$dir/$name.pid")
    if kill -0 "$pid" 2> /dev/null; then
      kill "$pid"
      for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2> /dev/null && kill -9 "$pid"
    fi
    rm -f "$dir/$name.pid"
  done
}

fail() {  # what failed, and the log that says why
  echo "one_node_slurm: $1" >&2
  [ -n "${2:-}" ] && [ -f "$2" ] && { echo "--- the end of $2:" >&2; tail -n 20 "$2" >&2; }
  stop
  exit 1
}

# Waits for a daemon's pid file and checks that the process lives.
started() {
  local name=$1 log=$2
  for _ in $(seq 100); do
    if [ -s "$dir/$name.pid" ] && kill -0 "$(cat "$dir/$name.pid")" 2> /dev/null; then return 0; fi
    sleep 0.1
  done
  fail "$name did not start" "$log"
}

free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

case "$command" in
  stop)
    stop
    exit 0
    ;;
  start) ;;
  *) echo "usage: one_node_slurm.sh start|stop DIR" >&2; exit 2 ;;
esac

for program in munged mungekey slurmctld slurmd sinfo; do
  command -v "$program" > /dev/null || fail "$program is not installed (toolchain/setup.sh installs munge, slurmctld, slurmd, slurm-client)"
done
[ "$(id -u)" -eq 0 ] || fail "needs root (SlurmUser=root, as the one-node set-up is measured)"
mkdir -p "$dir"/{state,spool,munge}
dir=$(cd "$dir" && pwd)
stop  # what an earlier run in DIR left

# munge: a key of its own and a socket in DIR.
rm -f "$dir/munge/munge.key"
mungekey --create --keyfile="$dir/munge/munge.key" > /dev/null 2>&1 || fail "mungekey could not create a key"
chmod 700 "$dir/munge"
chmod 600 "$dir/munge/munge.key"
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munge/munge.seed" --force 2>> "$dir/munged.log" ||
  fail "munged did not start" "$dir/munged.log"
started munged "$dir/munged.log"

host=$(hostname -s)
cpus=$(nproc)
cat > "$dir/slurm.conf" <<CONF
# One-node Slurm for the cluster test (verification/cluster/one_node_slurm.sh).
ClusterName=tandem-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=tandem Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" -i 2>> "$dir/slurmctld.log" || fail "slurmctld did not start" "$dir/slurmctld.log"
started slurmctld "$dir/slurmctld.log"
slurmd -f "$SLURM_CONF" -N "$host" 2>> "$dir/slurmd.log" || fail "slurmd did not start" "$dir/slurmd.log"
started slurmd "$dir/slurmd.log"

# The node idle: the cluster takes jobs.
for _ in $(seq 150); do
  state=$(sinfo -h -n "$host" -o %T 2> /dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "the node is '${state:-unknown}', not idle, 30 s after slurmd started" "$dir/slurmctld.log"
echo "export SLURM_CONF=$SLURM_CONF" > "$dir/env"
echo "one_node_slurm: node $host idle ($cpus CPUs); source $dir/env"
