"""Predicted LAMMPS cost of a configuration's dynamics from its atom-steps.

    python benchmarks/predict_cost.py config.paper.yaml [atom_steps_per_second]

The config is config.yaml with each given file merged onto it as ``snakemake
--configfile`` merges (:func:`springflow.config.merged_config`); ``config.yaml`` alone
prices the default run. ``--calibrate=RESULTS`` also prices the relaxations from the
``minimize`` benchmarks of an earlier run's results/ (a network measured there costs what it
cost; others, the median per-particle cost of their kind and multi-start regime).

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


def relaxation_networks(cfg: dict) -> list[str]:
    """Canonical names of every network the config relaxes (scenes, products, study)."""
    from springflow.config import study_networks

    names = [n for sc in (cfg.get("scenes") or {}).values() for n in sc["networks"]]
    names += (cfg.get("shapes") or {}).get("networks", [])
    names += (cfg.get("work_precision") or {}).get("networks", [])
    return list(dict.fromkeys(networks.canonical_list(names, cfg) + study_networks(cfg)))


def calibration(results: Path) -> dict[str, float]:
    """{network: wall seconds} of the minimize jobs of an earlier run (Snakemake's
    ``benchmark:`` files under results/benchmarks/minimize/)."""
    out = {}
    for f in sorted((results / "benchmarks" / "minimize").glob("*.tsv")):
        rows = f.read_text().splitlines()
        if len(rows) >= 2:
            out[f.stem] = float(rows[-1].split("\t")[0])
    return out


def predict_relaxations(cfg: dict, measured: dict[str, float]) -> tuple[float, list[str]]:
    """Predicted wall seconds of the config's relaxations: a network measured before costs
    what it cost; another costs what the measured networks of its family and multi-start
    regime cost per particle (median), times its V. Returns (seconds, networks guessed)."""
    import numpy as np

    cap = (cfg.get("relaxation") or {}).get("multistart_max_V")

    def regime(name):
        spec = networks.resolve(name, cfg)
        V = networks.size(spec)
        multi = networks.family(spec) == "amorphous" and (cap is None or V <= cap)
        return networks.family(spec), multi, V

    per_V = {}
    for name, wall in measured.items():
        try:
            fam, multi, V = regime(name)
        except Exception:  # noqa: BLE001 - a stale name of another config
            continue
        per_V.setdefault((fam, multi), []).append(wall / V)
    total, guessed = 0.0, []
    for name in relaxation_networks(cfg):
        if name in measured:
            total += measured[name]
            continue
        fam, multi, V = regime(name)
        rates = per_V.get((fam, multi)) or [w for ws in per_V.values() for w in ws]
        total += float(np.median(rates)) * V
        guessed.append(name)
    return total, guessed


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--calibrate=")]
    cal = [a.split("=", 1)[1] for a in sys.argv[1:] if a.startswith("--calibrate=")]
    files = [ROOT / "config.yaml"]
    if Path(args[0]).resolve() != files[0].resolve():
        files.append(Path(args[0]))
    cfg = merged_config(*files)
    if len(args) > 1:
        rate = float(args[1])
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
    if cal:
        secs, guessed = predict_relaxations(cfg, calibration(Path(cal[0])))
        st = cfg.get("stress_free_study") or {}
        methods = len(st.get("methods") or {}) * len(st.get("method_sizes") or []) * float(
            st.get("cpu_budget_s", 60.0))
        print(f"relaxations: {secs / 60:.1f} core-min ({len(guessed)} networks priced from "
              f"the measured per-particle cost of their kind), stress-free methods at most "
              f"{methods / 60:.1f} core-min (their budget): "
              f"{(secs + methods) / 7200:.2f} h on 2 cores")
