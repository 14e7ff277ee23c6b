#!/usr/bin/env bash
# A throw-away single-node Slurm (munged + slurmctld + slurmd) living entirely in one directory, for the
# sweep's --scheduler slurm test. Nothing under /etc is touched: clients find it through SLURM_CONF.
#   slurm_test_cluster.sh start DIR   start the daemons, wait until the node is idle, print SLURM_CONF=...
#   slurm_test_cluster.sh stop DIR    stop the daemons by the pids they wrote into DIR
# Exit status 77 from start means the Slurm or munge binaries are absent (the test then skips). Keep DIR
# short: munge's socket path must fit in 108 bytes.
set -euo pipefail

action=${1:?start or stop}
dir=$(realpath -m "${2:?directory}")

# The daemons live in sbin, which is not on every PATH.
export PATH="$PATH:/usr/sbin:/sbin"

stop_cluster() {
  # Stop in reverse order of start; each daemon is stopped by its own pid, never by name.
  local name pid
  for name in slurmd slurmctld munged; do
    [[ -f "$dir/$name.pid" ]] || continue
    pid=$(cat "$dir/$name.pid")
    [[ -n "$pid" ]] && kill "$pid" 2>/dev/null || true
  done
  for name in slurmd slurmctld munged; do
    [[ -f "$dir/$name.pid" ]] || continue
    pid=$(cat "$dir/$name.pid")
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$dir/$name.pid"
  done
}

if [[ "$action" == stop ]]; then
  stop_cluster
  exit 0
fi

for binary in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$binary" > /dev/null || { echo "slurm test cluster: $binary not found" >&2; exit 77; }
done

mkdir -p "$dir"/{state,spool,log}
# Whatever fails from here on, leave no daemon behind.
ready=0
trap '[[ $ready == 1 ]] || stop_cluster' EXIT
host=$(hostname -s)
user=$(id -un)
# Ports picked from the pid so that two test runs on one machine do not collide with each other.
port=$((20000 + ($$ % 20000)))

# munge refuses a key readable by others; 1024 random bytes as the toolchain notes say.
head -c 1024 /dev/urandom > "$dir/munge.key"
chmod 400 "$dir/munge.key"

cat > "$dir/slurm.conf" <<EOF
ClusterName=rollsimtest
SlurmctldHost=$host
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SchedulerType=sched/builtin
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
# Poll quickly: the test waits on job completion.
MessageTimeout=10
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=5
NodeName=$host CPUs=$(nproc) RealMemory=500 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

munged --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/log/munged.log" --seed-file="$dir/munged.seed"
export SLURM_CONF="$dir/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N "$host"

# Ready when the node reports idle; give up after 30 s with the logs to explain why.
for _ in $(seq 300); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  if [[ "$state" == idle* ]]; then
    ready=1
    echo "SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.1
done
echo "slurm test cluster: node never became idle (state '$state')" >&2
tail -n 20 "$dir"/log/*.log >&2 || true
exit 1
