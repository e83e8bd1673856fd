#!/usr/bin/env bash
# Stop the one-node SLURM cluster of start.sh (slurmd, slurmctld; munged is left for other
# users of munge unless --all). Idempotent; its state stays in $SPRINGFLOW_SLURM_DIR.
set -euo pipefail
STATE=${SPRINGFLOW_SLURM_DIR:-/var/tmp/springflow-slurm}
for d in slurmd slurmctld; do
    if [ -f "$STATE/$d.pid" ] && kill -0 "$(cat "$STATE/$d.pid")" 2>/dev/null; then
        kill "$(cat "$STATE/$d.pid")"
        for _ in $(seq 20); do kill -0 "$(cat "$STATE/$d.pid")" 2>/dev/null || break; sleep 0.5; done
    fi
    rm -f "$STATE/$d.pid"
done
if [ "$(readlink -f /etc/slurm/slurm.conf 2>/dev/null)" = "$(readlink -f "$STATE/slurm.conf")" ]; then
    rm -f /etc/slurm/slurm.conf
fi
if [ "${1:-}" = "--all" ]; then pkill -x munged || true; fi
echo "SLURM cluster stopped"
