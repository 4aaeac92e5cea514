#!/usr/bin/env bash
# A single-node SLURM cluster for tests: munged, slurmctld and slurmd started as plain daemons
# (no systemd, no cgroups), everything in one folder, as root.
#
#   bash slurm_cluster.sh start DIR   # writes DIR/slurm.conf, DIR/env.sh; exits 0 when the node
#                                     # is idle, 3 when the daemons cannot start (why: stderr)
#   . DIR/env.sh                      # SLURM_CONF for sbatch, squeue, scancel, sacct
#   bash slurm_cluster.sh stop DIR    # stops the three daemons (only those started here)
#
# The node is this machine (`hostname -s`, at 127.0.0.1) with all its CPUs; select/cons_tres,
# one partition `debug`, no accounting database (sacct is not available: use squeue, scontrol
# and the jobs' output files). Finished jobs stay in `scontrol show job` for 5 minutes.
set -u

ACTION=${1:?usage: slurm_cluster.sh start|stop DIR}
DIR=${2:?usage: slurm_cluster.sh start|stop DIR}

cant_start() {
  echo "slurm_cluster: $*" >&2
  for f in "$DIR"/munged.log "$DIR"/slurmctld.log "$DIR"/slurmd.log; do
    [ -s "$f" ] && { echo "--- $f" >&2; tail -n 15 "$f" >&2; }
  done
  exit 3
}

# Stops the daemon whose pid file is DIR/NAME.pid, if it runs.
stop_daemon() {
  local pidfile=$DIR/$1.pid pid
  [ -s "$pidfile" ] || return 0
  pid=$(cat "$pidfile")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null
}

if [ "$ACTION" = stop ]; then
  stop_daemon slurmd
  stop_daemon slurmctld
  stop_daemon munged
  exit 0
fi
[ "$ACTION" = start ] || { echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2; }

for program in munged slurmctld slurmd sbatch sinfo; do
  command -v "$program" >/dev/null || cant_start "$program is not installed (apt-get install slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || cant_start "must run as root (the daemons run as root here)"

mkdir -p "$DIR/spool" "$DIR/state" "$DIR/munge"
chmod 700 "$DIR" "$DIR/munge"
NODE=$(hostname -s)
CPUS=$(nproc)

# Two TCP ports nothing listens on (bash's /dev/tcp connects only where something listens).
free_port() {
  local port
  for _ in $(seq 1 50); do
    port=$((20000 + RANDOM % 20000))
    (echo >"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return; }
  done
  return 1
}
CTLD_PORT=$(free_port) && SLURMD_PORT=$(free_port) || cant_start "no free TCP port found"
[ "$CTLD_PORT" != "$SLURMD_PORT" ] || SLURMD_PORT=$((CTLD_PORT + 1))

# munge: a fresh key, its own socket
dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$DIR/munge/munge.key"
SOCKET=$DIR/munge/munge.socket
munged --force --key-file="$DIR/munge/munge.key" --socket="$SOCKET" \
  --pid-file="$DIR/munged.pid" --log-file="$DIR/munged.log" --seed-file="$DIR/munge/seed" ||
  cant_start "munged did not start"

cat >"$DIR/slurm.conf" <<CONF
ClusterName=swarmsense-test
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCKET
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=debug Nodes=$NODE Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
echo "export SLURM_CONF=$DIR/slurm.conf" >"$DIR/env.sh"
export SLURM_CONF=$DIR/slurm.conf

slurmctld -f "$SLURM_CONF" || cant_start "slurmctld did not start"
slurmd -f "$SLURM_CONF" -N "$NODE" || cant_start "slurmd did not start"
# the node must come up idle within 30 s
for _ in $(seq 1 150); do
  state=$(sinfo -h -n "$NODE" -o %t 2>/dev/null)
  case "$state" in idle*) echo "slurm_cluster: node $NODE idle ($CPUS CPUs), SLURM_CONF=$SLURM_CONF"; exit 0 ;; esac
  sleep 0.2
done
cant_start "node $NODE is not idle after 30 s (state '${state:-none}')"
