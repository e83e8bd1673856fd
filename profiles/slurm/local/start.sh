#!/usr/bin/env bash
# Start a one-node SLURM cluster on this machine (munge, slurmctld, slurmd), for trying
# `snakemake --profile profiles/slurm` and for the `slurm` tests without a real cluster.
#
#   bash profiles/slurm/local/start.sh      # as root; installs slurm-wlm and munge if absent
#
# Its config is $SPRINGFLOW_SLURM_DIR/slurm.conf (default /var/tmp/springflow-slurm), linked
# from /etc/slurm/slurm.conf (refused if that file belongs to another SLURM set-up).
#
# Idempotent: a running cluster is left running (its config is rewritten only if it
# changed, then the daemons are restarted). The node has this machine's cores and its
# memory less 1 GB; no cgroups (proctrack/linuxproc, task/none), memory requests enforced
# by the accounting sampler (jobacct_gather/linux with OverMemoryKill), no accounting
# database (the executor plugin polls squeue; MinJobAge keeps ended jobs visible for a day).
# Stop it with profiles/slurm/local/stop.sh.
set -euo pipefail

STATE=${SPRINGFLOW_SLURM_DIR:-/var/tmp/springflow-slurm}
CONF=$STATE/slurm.conf

if [ "$(id -u)" != 0 ]; then
    echo "start.sh: run as root (it starts munged, slurmctld and slurmd)" >&2
    exit 1
fi
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null \
        || ! command -v munged >/dev/null; then
    echo "installing slurm-wlm and munge (Debian packages)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi

mkdir -p "$STATE"/{state,spool,log}
HOST=$(hostname -s)
CPUS=$(nproc)
MEM_MB=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024 ))

cat > "$CONF.new" <<CONF
# one-node cluster of springflow (profiles/slurm/local/start.sh)
ClusterName=springflow
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$STATE/state
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/log/slurmctld.log
SlurmdLogFile=$STATE/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=pmi2
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherParams=OverMemoryKill
JobAcctGatherFrequency=task=1
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MinJobAge=86400
KillWait=5
OverTimeLimit=0
InactiveLimit=0
ReturnToService=2
SchedulerType=sched/backfill
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=compute Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF

running() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

# munge: the key the package made (or a new one), its run directory, the daemon
mkdir -p /run/munge /var/log/munge /var/lib/munge
chown munge:munge /run/munge /var/log/munge /var/lib/munge /etc/munge
[ -s /etc/munge/munge.key ] || { mungekey --create --force; chown munge:munge /etc/munge/munge.key; }
if ! munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
    runuser -u munge -- /usr/sbin/munged --force
fi

# SLURM's own place for the config: the executor's job steps clear SLURM_* variables, so
# srun inside a job finds the cluster only there. A config that is not ours is left alone.
ETC=/etc/slurm/slurm.conf
if [ -e "$ETC" ] && [ "$(readlink -f "$ETC")" != "$(readlink -f "$CONF")" ] \
        && ! grep -q "profiles/slurm/local/start.sh" "$ETC"; then
    echo "start.sh: $ETC belongs to another SLURM set-up; not starting a local cluster" >&2
    rm -f "$CONF.new"
    exit 1
fi
mkdir -p /etc/slurm

changed=1
if [ -f "$CONF" ] && cmp -s "$CONF" "$CONF.new"; then changed=0; fi
mv "$CONF.new" "$CONF"
ln -sfn "$CONF" "$ETC"
if [ "$changed" = 1 ]; then
    running "$STATE/slurmd.pid" && kill "$(cat "$STATE/slurmd.pid")" || true
    running "$STATE/slurmctld.pid" && kill "$(cat "$STATE/slurmctld.pid")" || true
    sleep 1
fi
running "$STATE/slurmctld.pid" || slurmctld -f "$CONF"
running "$STATE/slurmd.pid" || slurmd -f "$CONF" -N "$HOST"

export SLURM_CONF=$CONF
for _ in $(seq 60); do
    state=$(sinfo -h -N -n "$HOST" -o %T 2>/dev/null || true)
    case "$state" in
        idle*|mixed*|allocated*) echo "SLURM cluster up: node $HOST ($CPUS cores, $MEM_MB MB), $state"
                                 exit 0 ;;
        down*|drain*) scontrol update nodename="$HOST" state=resume >/dev/null 2>&1 || true ;;
    esac
    sleep 1
done
echo "start.sh: the node did not become idle; see $STATE/log/" >&2
sinfo -N >&2 || true
exit 1
