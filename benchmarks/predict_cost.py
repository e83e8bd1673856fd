"""Predicted LAMMPS cost of a configuration's dynamics from its atom-steps.

    python benchmarks/predict_cost.py config.paper.yaml [atom_steps_per_second]
        [--calibrate=RESULTS] [--json=PATH]

The config is config.yaml with each given file merged onto it as ``snakemake
--configfile`` merges (:func:`springflow.config.merged_config`); ``config.yaml`` alone
prices the default run. ``--calibrate=RESULTS`` also prices the relaxations from the
``minimize`` benchmarks of an earlier run's results/ (a network measured there costs what it
cost; others, the median per-particle cost of their kind and multi-start regime).
``--json=PATH`` writes the prediction (seconds on 2 cores, ``total_seconds_2cores``) for
:mod:`springflow.reference`'s provenance.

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
sys.path.insert(0, str(ROOT / "benchmarks"))  # workflow_share

from springflow import networks  # noqa: E402
from springflow.config import merged_config  # noqa: E402
from springflow.scenes import scene_cases  # noqa: E402


def atom_steps(cfg: dict, collapse: list[dict] | None = None) -> list[dict]:
    """Every NVE job's atom-steps (particles x replicas x steps). With ``collapse`` (the
    ``collapse`` rows of an earlier run's crumpling.json), a job that halts (``halt_below``)
    is priced at its expected length (:func:`expected_halt_fraction`), else in full."""
    rows = []
    for name, sc in (cfg.get("scenes") or {}).items():
        dt = sc.get("dt", 0.01)
        steps = int(round(sc["duration"] / dt))
        for net in sc["networks"]:
            spec = networks.resolve(net, cfg)
            V = networks.size(spec)
            for case, dist in scene_cases(sc).items():
                frac = 1.0
                if collapse is not None and sc.get("halt_below") and "gamma" in dist:
                    frac = expected_halt_fraction(collapse, networks.family(spec),
                                                  dist["gamma"], sc["replicas"],
                                                  sc["duration"], f"{sc['halt_below']:g}")
                rows.append({"scene": name, "network": net, "case": case,
                             "atom_steps": V * sc["replicas"] * steps * frac,
                             "upper_bound_atom_steps": V * sc["replicas"] * steps,
                             "fraction": frac})
    return rows


def expected_halt_fraction(collapse: list[dict], family: str, gamma: float, replicas: int,
                           window: float, threshold: str) -> float:
    """Expected fraction of its window a halting crumpling job runs: it stops when the last
    of its ``replicas`` crosses the halt threshold, E[min(max_i tau_i, window)] / window,
    with tau_i drawn from the calibration run's collapse times of the same family at the
    nearest Gamma at or below ``gamma`` (pooled over its networks; slower, so conservative),
    replicas censored there counted as never crossing. 1 where nothing is known."""
    import numpy as np

    rows = [c for c in collapse if c["family"] == family and c["gamma"] <= gamma + 1e-12]
    if not rows:
        return 1.0
    g = max(c["gamma"] for c in rows)
    times, ok = [], []
    for c in rows:
        if abs(c["gamma"] - g) < 1e-12:
            by = c["tau_c_by_reading"]
            # the halt threshold's reading, else the deepest measured (crossed a bit earlier)
            rd = by.get(threshold) or by[min((k for k in by if k[0].isdigit()), key=float)]
            times += list(rd["times"])
            ok += [not x for x in rd["censored"]]
    t, ok = np.asarray(times, float), np.asarray(ok, bool)
    grid = np.linspace(0.0, window, 2001)
    cdf = (t[ok][None, :] <= grid[:, None]).sum(axis=1) / len(t)  # censored: never
    survive = 1.0 - cdf ** replicas  # P(the last replica has not crossed by t)
    return float(np.trapezoid(survive, grid) / window)


def nve_fixed_cost(results: Path) -> tuple[float, int]:
    """(mean seconds outside the integration loop per NVE job, jobs measured) of an earlier
    run: each job's ``benchmark:`` wall time minus the 'Loop time' of its LAMMPS log."""
    from workflow_share import LOOP as loop  # benchmarks/: the same 'Loop time' reader

    extra = []
    for tsv in sorted((results / "benchmarks" / "nve").glob("*/*/*.tsv")):
        scene, net, case = tsv.parent.parent.name, tsv.parent.name, tsv.stem
        logs = list((results / scene / net / case / "lammps").glob("*.log"))
        rows = tsv.read_text().splitlines()
        if len(rows) < 2 or not logs:
            continue
        loops = sum(float(m.group(1)) for lg in logs
                    for m in loop.finditer(lg.read_text(errors="replace")))
        extra.append(float(rows[-1].split("\t")[0]) - loops)
    return (sum(extra) / len(extra) if extra else 0.0), len(extra)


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
    args = [a for a in sys.argv[1:] if not a.startswith(("--calibrate=", "--json="))]
    cal = [a.split("=", 1)[1] for a in sys.argv[1:] if a.startswith("--calibrate=")]
    out_json = [a.split("=", 1)[1] for a in sys.argv[1:] if a.startswith("--json=")]
    files = [ROOT / "config.yaml"]
    if Path(args[0]).resolve() != files[0].resolve():
        files.append(Path(args[0]))
    cfg = merged_config(*files)
    if len(args) > 1:
        rate = float(args[1])
    else:
        res = json.loads((ROOT / "benchmarks/results.json").read_text())
        rate = min(res["throughput"], key=lambda r: abs(r["V"] - 1002))["lammps_atom_steps_per_s"]
    collapse = None
    if cal and (Path(cal[0]) / "figures" / "crumpling.json").is_file():
        collapse = json.loads((Path(cal[0]) / "figures" / "crumpling.json").read_text())[
            "collapse"]
    rows = atom_steps(cfg, collapse)
    total = sum(r["atom_steps"] for r in rows)
    upper = sum(r["upper_bound_atom_steps"] for r in rows)
    if collapse is not None:
        print(f"halting crumpling jobs priced from {cal[0]}/figures/crumpling.json: "
              f"{total:.3g} of {upper:.3g} atom-steps (upper bound {upper / rate / 7200:.2f} h "
              "on 2 cores)")
    print(f"{len(rows)} NVE jobs, {total:.3g} atom-steps; at {rate:.3g} atom-steps/s per "
          f"core: {total / rate / 3600:.2f} core-hours ({total / rate / 7200:.2f} h on 2 cores)")
    big = max(rows, key=lambda r: r["atom_steps"])
    print(f"largest job: {big['scene']}/{big['network']}/{big['case']}: "
          f"{big['atom_steps'] / rate / 60:.1f} min")
    pred = {"config_files": [str(f) for f in files], "nve_jobs": len(rows),
            "atom_steps": total, "atom_steps_per_second": rate,
            "nve_core_seconds": total / rate, "nve_seconds_2cores": total / rate / 2,
            "nve_upper_bound_seconds_2cores": upper / rate / 2,
            "halting_priced": collapse is not None}
    if cal:
        fixed, measured = nve_fixed_cost(Path(cal[0]))
        pred.update(nve_fixed_seconds_per_job=fixed, nve_fixed_jobs_measured=measured,
                    nve_seconds_2cores=pred["nve_seconds_2cores"] + fixed * len(rows) / 2)
        print(f"NVE fixed cost: {fixed:.2f} s per job outside the loop (mean of {measured} "
              f"jobs of {cal[0]}): {fixed * len(rows) / 7200:.2f} h on 2 cores")
        secs, guessed = predict_relaxations(cfg, calibration(Path(cal[0])))
        st = cfg.get("stress_free_study") or {}
        methods = len(st.get("methods") or {}) * len(st.get("method_sizes") or []) * float(
            st.get("cpu_budget_s", 60.0))
        print(f"relaxations: {secs / 60:.1f} core-min ({len(guessed)} networks priced from "
              f"the measured per-particle cost of their kind), stress-free methods at most "
              f"{methods / 60:.1f} core-min (their budget): "
              f"{(secs + methods) / 7200:.2f} h on 2 cores")
        pred.update(calibration=cal[0], relaxation_core_seconds=secs, networks_guessed=guessed,
                    methods_core_seconds=methods, relax_seconds_2cores=(secs + methods) / 2)
    pred["total_seconds_2cores"] = pred["nve_seconds_2cores"] + pred.get(
        "relax_seconds_2cores", 0.0)
    print(f"predicted: {pred['total_seconds_2cores']:.0f} s on 2 cores")
    if out_json:
        Path(out_json[0]).write_text(json.dumps(pred, indent=2) + "\n")
