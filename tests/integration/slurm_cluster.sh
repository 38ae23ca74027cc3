# A one-node Slurm 22.05 cluster on localhost for tests and benchmarks: munged, slurmctld and slurmd
# with their key, sockets, state, spool, logs and slurm.conf all in one folder. Source this file, call
# slurm_start DIR inside a network namespace of its own (root: slurmd runs jobs as their user), and
# slurm_stop when done; nothing outside DIR changes, and the namespace keeps the daemons' ports
# apart from any other Slurm on the machine.

# slurm_start DIR: starts the cluster and waits until its node is idle; exports SLURM_CONF.
slurm_start() {
  local d=$1
  mkdir -p "$d/state" "$d/spool"
  ip link set lo up
  # Slurm resolves its own listen address with AI_ADDRCONFIG, which ignores loopback: give the
  # namespace one more interface with an address (a veth pair that leads nowhere).
  ip link add fh-slurm0 type veth peer name fh-slurm1
  ip addr add 10.254.0.1/24 dev fh-slurm0
  ip link set fh-slurm0 up
  ip link set fh-slurm1 up
  mungekey -c -k "$d/munge.key"
  chmod 400 "$d/munge.key"
  munged --socket="$d/munge.sock" --key-file="$d/munge.key" --log-file="$d/munged.log" --pid-file="$d/munged.pid" \
    --seed-file="$d/munged.seed" --force
  local cpus mem
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)  # half the machine's memory, in MiB
  cat > "$d/slurm.conf" <<CONF
ClusterName=forehand
SlurmctldHost=localhost
AuthType=auth/munge
AuthInfo=socket=$d/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
# Jobs keep the nice value of the sbatch that submitted them (the default would give them slurmd's
# priority): a batch niced on a shared machine stays niced, and compares fairly with the local runner.
PropagatePrioProcess=1
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$d/slurm.conf"
  SLURM_DIR=$d
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF" -N localhost
  local deadline=$((SECONDS + 60))
  until [ "$(sinfo -h -o %T 2> /dev/null)" = idle ]; do
    if [ "$SECONDS" -ge "$deadline" ]; then
      echo "slurm_start: the node is not idle within 60 s ($(sinfo -h -o %T 2>&1)); logs:" >&2
      tail -n 5 "$d"/slurmctld.log "$d"/slurmd.log "$d"/munged.log >&2 || true
      return 1
    fi
    sleep 0.2
  done
}

# slurm_stop: stops the daemons slurm_start started (by their pid files) and waits until they are gone.
slurm_stop() {
  [ -n "${SLURM_DIR:-}" ] || return 0
  local f pids=()
  for f in slurmd slurmctld munged; do
    [ -s "$SLURM_DIR/$f.pid" ] && pids+=("$(cat "$SLURM_DIR/$f.pid")")
  done
  ((${#pids[@]})) || return 0
  kill "${pids[@]}" 2> /dev/null || true
  local deadline=$((SECONDS + 20)) p
  for p in "${pids[@]}"; do
    while kill -0 "$p" 2> /dev/null; do
      [ "$SECONDS" -lt "$deadline" ] || { kill -KILL "$p" 2> /dev/null || true; break; }
      sleep 0.1
    done
  done
  SLURM_DIR=
}
