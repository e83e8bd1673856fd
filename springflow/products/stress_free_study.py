"""Product ``stress_free_study``: the fraction of amorphous networks that relax
stress-free, against V and the number of seven-fold vertices."""

from __future__ import annotations

from .. import layout
from ..analysis.stats import binned_fractions, wilson_interval
from ..config import study_networks
from ..defaults import N7_BINS, STRESS_FREE_STRAIN
from ..records import net_spec
from ..search import METHODS

NAME = "stress_free_study"
CATEGORY = "Geometry"
CAPTION = ('Fraction of amorphous networks that relax stress-free (max strain <= 1e-9) against V '
           'and against the number of seven-fold vertices, with 95% Wilson intervals; residual '
           'strain of every network before and after multi-start.')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"stress_free_fraction": 1.0}
DEFINITION = f"stress-free: max|l - l0|/l0 <= {STRESS_FREE_STRAIN:g} after relaxation"


def enabled(config: dict) -> bool:
    return bool(study_networks(config))


def inputs(config: dict) -> dict[str, list[str]]:
    names = study_networks(config)
    return {"relax": layout.relaxed_files(names, "relax.json"),
            "topo": layout.mesh_files(names, "topology.json"),
            "methods": layout.method_files(config)}


def options(config: dict) -> dict:
    return {}


def study_row(rec: dict, topo: dict) -> dict:
    hist = {int(k): v for k, v in topo["coordination_histogram"].items()}
    return {
        "network": net_spec(rec),
        "V": rec["V"], "n5": hist.get(5, 0), "n7": hist.get(7, 0),
        "n_over7": sum(v for k, v in hist.items() if k > 7),
        "n_under5": sum(v for k, v in hist.items() if k < 5),
        "max_strain": rec["max_strain"], "residual_energy": rec["residual_energy"],
        "stress_free": rec["stress_free"], "best_attempt": rec["best_attempt"],
        "attempts": len(rec["attempts"]),
        "direct_max_strain": rec["attempts"][0]["max_dl"],
        "direct_seconds": rec["attempts"][0].get("wall_seconds"),
        "multistart_seconds": sum(a.get("wall_seconds", 0.0) for a in rec["attempts"]),
    }


def method_summary(method: str, V: int, rows: list[dict], flag: str, seconds: str) -> dict:
    """One (method, V) of ``methods``: networks tried, stress-free, Wilson interval, CPU."""
    k = sum(bool(r[flag]) for r in rows)
    lo, hi = wilson_interval(k, len(rows)) if rows else (None, None)
    return {"method": method, "description": METHODS[method], "V": V, "tried": len(rows),
            "stress_free": k, "fraction": k / len(rows) if rows else None, "low": lo,
            "high": hi, "cpu_seconds": float(sum(r[seconds] or 0.0 for r in rows))}


def methods_table(rows: list[dict], method_records: list) -> list[dict]:
    """``direct`` and ``multistart`` from the study's own relaxations, then every run
    method, per V."""
    out = []
    for V in sorted({r["V"] for r in rows}):
        own = [r for r in rows if r["V"] == V]
        direct = [{**r, "direct_ok": r["direct_max_strain"] <= STRESS_FREE_STRAIN} for r in own]
        out.append(method_summary("direct", V, direct, "direct_ok", "direct_seconds"))
        out.append(method_summary("multistart", V, own, "stress_free", "multistart_seconds"))
    for rec in method_records:
        out.append({**method_summary(rec["method"], rec["V"], rec["rows"], "stress_free",
                                     "cpu_seconds"),
                    "cpu_budget_s": rec["cpu_budget_s"], "options": rec["options"],
                    "seeds": [r["seed"] for r in rec["rows"]],
                    "rg_over_R": [r.get("rg_over_R") for r in rec["rows"]],
                    "defects": [r["defects"] for r in rec["rows"]]})
    return out


def measure(records: dict, options: dict) -> dict:
    rows = [study_row(r, t["topology"]) for r, t in zip(records["relax"], records["topo"],
                                                         strict=True)]
    by_V = binned_fractions(rows, "V", [(v, v) for v in sorted({r["V"] for r in rows})],
                            "stress_free")
    by_n7 = binned_fractions(rows, "n7", N7_BINS, "stress_free")
    relax = records["relax"]
    methods = methods_table(rows, records.get("methods", []))
    return {"product": NAME, "stress_free_threshold": STRESS_FREE_STRAIN, "by_V": by_V,
            "by_n7": by_n7, "networks": rows, "methods": methods,
            "method_notes": "direct: the first attempt of each study network (its LAMMPS "
                            "wall time); multistart: the whole configured relaxation; "
                            "others: run within cpu_budget_s per (method, V), CPU = Python "
                            "process time + LAMMPS wall time (one core each). Intervals: "
                            "95% Wilson.",
            "runs": [r.path for r in relax] + [m.path for m in records.get("methods", [])],
            "strategy": relax[0]["strategy"] if relax else None}


def plot(result: dict):
    from ..plotting.study import plot_stress_free_study

    return plot_stress_free_study(result["networks"], result["by_V"], result["by_n7"],
                                  result["methods"])
