"""What a run on a SLURM cluster submitted and held: its jobs after a given job id.

    python benchmarks/cluster_jobs.py FIRST_ID [--last ID] [--json PATH]

Reads ``squeue --states=all`` (the local cluster keeps no accounting database; its
``MinJobAge`` keeps ended jobs listed for a day, profiles/slurm/local/start.sh) for the jobs
with ids above FIRST_ID (and at most ``--last``): each job's comment (the executor plugin's
``rule_<rule>_wildcards_...`` or, for a group job, ``rule_<group>_<rules>``), CPUs, state
and elapsed time. Prints the submissions per rule or group, their elapsed seconds and the
allocation they held (CPUs x elapsed, core-seconds), whole seconds as SLURM reports them.
"""

from __future__ import annotations

import argparse
import json
import subprocess
from collections import defaultdict

from springflow.costs import GROUPS


def seconds(elapsed: str) -> int:
    """SLURM's elapsed time ([D-]H:MM:SS or M:SS) in seconds."""
    days, _, clock = elapsed.rpartition("-")
    parts = [int(p) for p in clock.split(":")]
    while len(parts) < 3:
        parts.insert(0, 0)
    h, m, s = parts
    return (int(days) if days else 0) * 86400 + h * 3600 + m * 60 + s


def kind(comment: str) -> str:
    """A job's rule, or ``group <name>`` for a group job (comment ``rule_small_...``)."""
    name = comment.removeprefix("rule_").split("_wildcards_")[0]
    for group in GROUPS:
        if name.startswith(group + "_"):
            return f"group {group}"
    return name


def jobs(first: int, last: int | None = None) -> list[dict]:
    out = subprocess.run(["squeue", "--states=all", "-h", "-o", "%i|%k|%C|%T|%M"],
                         capture_output=True, text=True, check=True).stdout
    rows = []
    for line in out.splitlines():
        jid, comment, cpus, state, elapsed = line.split("|")
        if jid.isdigit() and int(jid) > first and (last is None or int(jid) <= last):
            rows.append({"id": int(jid), "kind": kind(comment), "cpus": int(cpus),
                         "state": state, "seconds": seconds(elapsed)})
    return sorted(rows, key=lambda r: r["id"])


def summary(rows: list[dict]) -> dict:
    by = defaultdict(lambda: {"submissions": 0, "seconds": 0, "core_seconds": 0})
    for r in rows:
        b = by[r["kind"]]
        b["submissions"] += 1
        b["seconds"] += r["seconds"]
        b["core_seconds"] += r["seconds"] * r["cpus"]
    total = {k: sum(b[k] for b in by.values()) for k in ("submissions", "seconds",
                                                          "core_seconds")}
    states = sorted({r["state"] for r in rows})
    return {"by_kind": dict(sorted(by.items())), "total": total, "states": states}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("first", type=int, help="the last job id before the run")
    ap.add_argument("--last", type=int, default=None, help="the run's last job id")
    ap.add_argument("--json", default=None, help="write the summary here")
    args = ap.parse_args()
    s = summary(jobs(args.first, args.last))
    print("| rule or group | submissions | elapsed s | allocation core-s |")
    print("| --- | --- | --- | --- |")
    for k, b in {**s["by_kind"], "total": s["total"]}.items():
        print(f"| {k} | {b['submissions']} | {b['seconds']} | {b['core_seconds']} |")
    print(f"states: {', '.join(s['states'])}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(s, fh, indent=1)


if __name__ == "__main__":
    main()
