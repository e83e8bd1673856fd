"""Predicted LAMMPS cost of a configuration's dynamics from its atom-steps.

    python benchmarks/predict_cost.py config.paper.yaml [atom_steps_per_second]

The config is config.yaml with each given file merged onto it as ``snakemake
--configfile`` merges (:func:`springflow.config.merged_config`); ``config.yaml`` alone
prices the default run.

Counts every NVE job's atom-steps (particles x replicas x steps; a crumpling job that
halts early costs less, so this is an upper bound) and divides by the rate measured by
benchmarks/bench.py (default: the V = 1002 LAMMPS throughput in benchmarks/results.json).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from springflow import networks  # noqa: E402
from springflow.config import merged_config  # noqa: E402
from springflow.scenes import scene_cases  # noqa: E402


def atom_steps(cfg: dict) -> list[dict]:
    rows = []
    for name, sc in (cfg.get("scenes") or {}).items():
        dt = sc.get("dt", 0.01)
        steps = int(round(sc["duration"] / dt))
        for net in sc["networks"]:
            V = networks.size(networks.resolve(net, cfg))
            for case in scene_cases(sc):
                rows.append({"scene": name, "network": net, "case": case,
                             "atom_steps": V * sc["replicas"] * steps})
    return rows


if __name__ == "__main__":
    files = [ROOT / "config.yaml"]
    if Path(sys.argv[1]).resolve() != files[0].resolve():
        files.append(Path(sys.argv[1]))
    cfg = merged_config(*files)
    if len(sys.argv) > 2:
        rate = float(sys.argv[2])
    else:
        res = json.loads((ROOT / "benchmarks/results.json").read_text())
        rate = min(res["throughput"], key=lambda r: abs(r["V"] - 1002))["lammps_atom_steps_per_s"]
    rows = atom_steps(cfg)
    total = sum(r["atom_steps"] for r in rows)
    print(f"{len(rows)} NVE jobs, {total:.3g} atom-steps; at {rate:.3g} atom-steps/s per "
          f"core: {total / rate / 3600:.2f} core-hours ({total / rate / 7200:.2f} h on 2 cores)")
    big = max(rows, key=lambda r: r["atom_steps"])
    print(f"largest job: {big['scene']}/{big['network']}/{big['case']}: "
          f"{big['atom_steps'] / rate / 60:.1f} min")
