#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for tests (docs/scale-out.md): munged, slurmctld and
# slurmd started by hand (no systemd), state and spool in DIR, stopped by their PIDs.
#   cluster.sh start DIR   writes DIR/slurm.conf (also /etc/slurm/slurm.conf: srun inside jobs reads
#                          only that), starts the daemons, waits until the node is idle
#   cluster.sh stop DIR    stops what `start DIR` started and removes the /etc/slurm copy
# Packages: slurmctld slurmd slurm-client munge (scripts/install-deps.sh). Ports 6817/6818 are
# machine-wide, so a second cluster is refused.
set -euo pipefail
action=${1:-}
dir=${2:-}
[ -n "$action" ] && [ -n "$dir" ] || { echo "usage: cluster.sh start|stop DIR" >&2; exit 2; }
etc_conf=/etc/slurm/slurm.conf
marker="# btfcut one-node test cluster"

port_in_use() { (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }

stop() {
  for daemon in slurmd slurmctld munged; do
    local pidfile=$dir/$daemon.pid
    [ -f "$pidfile" ] || continue
    local pid
    pid=$(cat "$pidfile")
    if kill -0 "$pid" 2> /dev/null; then
      kill "$pid"
      for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2> /dev/null && kill -9 "$pid"
    fi
    rm -f "$pidfile"
  done
  if [ -f "$etc_conf" ] && head -1 "$etc_conf" | grep -qF "$marker"; then rm -f "$etc_conf"; fi
  echo "cluster: stopped"
}

if [ "$action" = stop ]; then
  stop
  exit 0
fi
[ "$action" = start ] || { echo "cluster.sh: unknown action '$action' (start or stop)" >&2; exit 2; }
for tool in munged slurmctld slurmd sinfo sbatch; do
  command -v "$tool" > /dev/null || { echo "cluster.sh: $tool is missing: bash scripts/install-deps.sh installs Slurm" >&2; exit 1; }
done
for port in 6817 6818; do
  if port_in_use "$port"; then
    echo "cluster.sh: port $port is in use: another Slurm cluster runs on this machine; not starting a second" >&2
    exit 1
  fi
done
if [ -f "$etc_conf" ] && ! head -1 "$etc_conf" | grep -qF "$marker"; then
  echo "cluster.sh: $etc_conf exists and is not ours (a real Slurm installation?); not overwriting it" >&2
  exit 1
fi
if [ -S /run/munge/munge.socket.2 ] && pgrep -x munged > /dev/null; then
  echo "cluster.sh: a munged already runs on this machine; not starting a second" >&2
  exit 1
fi

mkdir -p "$dir/state" "$dir/spool"
dir=$(cd "$dir" && pwd)
trap 'echo "cluster.sh: start failed; stopping what started (logs in $dir)" >&2; stop' ERR

# munge: the key the package created, the socket folder first, the daemon as the munge user.
[ -f /etc/munge/munge.key ] || { echo "cluster.sh: /etc/munge/munge.key is missing (the munge package makes it)" >&2; exit 1; }
mkdir -p /run/munge /var/log/munge /var/lib/munge
chown munge:munge /run/munge /var/log/munge /var/lib/munge
setpriv --reuid=munge --regid=munge --init-groups munged --foreground > "$dir/munged.log" 2>&1 &
echo $! > "$dir/munged.pid"
for _ in $(seq 50); do [ -S /run/munge/munge.socket.2 ] && break; sleep 0.1; done
[ -S /run/munge/munge.socket.2 ] || { echo "cluster.sh: munged did not start ($dir/munged.log)" >&2; false; }

cpus=$(nproc)
memory=$(awk '/MemTotal/ { print int($2 / 1024 * 0.8) }' /proc/meminfo)
host=$(hostname -s)
cat > "$dir/slurm.conf" <<CONF
$marker ($dir)
ClusterName=btfcut
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.own.pid
SlurmdPidFile=$dir/slurmd.own.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MailProg=/bin/true
ReturnToService=2
# Above the Snakemake executor's 180 s gap between squeue polls: finished jobs stay listed.
MinJobAge=600
SchedulerParameters=sched_interval=1
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
mkdir -p /etc/slurm
cp "$dir/slurm.conf" "$etc_conf"
export SLURM_CONF=$dir/slurm.conf
slurmctld -D -f "$SLURM_CONF" > "$dir/slurmctld.out" 2>&1 &
echo $! > "$dir/slurmctld.pid"
# The node's name in the config is localhost; the machine's host name is not.
slurmd -D -N localhost -f "$SLURM_CONF" > "$dir/slurmd.out" 2>&1 &
echo $! > "$dir/slurmd.pid"
for _ in $(seq 150); do
  state=$(sinfo -h -N -o %T 2> /dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
if [ "$state" != idle ]; then
  echo "cluster.sh: the node is '${state:-not listed}' after 30 s ($dir/slurmctld.log, $dir/slurmd.log)" >&2
  false
fi
trap - ERR
echo "cluster: one node idle ($cpus CPUs); export SLURM_CONF=$dir/slurm.conf"
