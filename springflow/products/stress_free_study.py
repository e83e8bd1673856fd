"""Product ``stress_free_study``: the fraction of amorphous networks that relax
stress-free, against V and the number of seven-fold vertices."""

from __future__ import annotations

from .. import layout
from .. import networks as _networks
from ..analysis.stats import binned_fractions, wilson_interval
from ..defaults import FOLDED_RG_OVER_R, N7_BINS, STRESS_FREE_STRAIN
from ..records import net_spec
from ..search import METHODS
from .base import Product
from .page import table
from .tables.stress_free_study import readings  # its table of readings

NAME = "stress_free_study"
CATEGORY = "Geometry"
CAPTION = ('Fraction of amorphous networks that relax stress-free (max strain <= 1e-9) against V '
           'and against the number of seven-fold vertices, with 95% Wilson intervals; residual '
           'strain of every network before and after multi-start.')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"stress_free_fraction": 1.0}
DEFINITION = f"stress-free: max|l - l0|/l0 <= {STRESS_FREE_STRAIN:g} after relaxation"


def study_networks(config: dict) -> list[str]:
    """Canonical names of the amorphous networks of the stress-free study."""
    st = config.get("stress_free_study") or {}
    return [_networks.canonical_name({"kind": "amorphous", "n": n, "seed": s})
            for n in st.get("sizes", []) for s in st.get("seeds", [])]


def enabled(config: dict) -> bool:
    return bool(study_networks(config))


def inputs(config: dict) -> dict[str, list[str]]:
    names = study_networks(config)
    return {"relax": layout.relaxed_files(names, "relax.json"),
            "topo": layout.mesh_files(names, "topology.json"),
            "data": layout.relaxed_files(names, "minimized.data"),
            "mesh": layout.mesh_files(names, "mesh.npz"),
            "methods": method_files(config)}


def method_files(config: dict) -> list[str]:
    """The rows of every (method, V) the stress-free study runs beyond its own networks."""
    st = config.get("stress_free_study") or {}
    return [layout.METHOD.format(method=m, size=v) for m in (st.get("methods") or {})
            for v in st.get("method_sizes") or []]


def options(config: dict) -> dict:
    return {}


def study_row(rec: dict, topo: dict, rg_over_R: float | None = None) -> dict:
    hist = {int(k): v for k, v in topo["coordination_histogram"].items()}
    return {
        "network": net_spec(rec),
        "V": rec["V"], "n5": hist.get(5, 0), "n7": hist.get(7, 0),
        "n_over7": sum(v for k, v in hist.items() if k > 7),
        "n_under5": sum(v for k, v in hist.items() if k < 5),
        "max_strain": rec["max_strain"], "residual_energy": rec["residual_energy"],
        "stress_free": rec["stress_free"], "best_attempt": rec["best_attempt"],
        "rg_over_R": rg_over_R,
        "folded": None if rg_over_R is None else bool(rg_over_R < FOLDED_RG_OVER_R),
        "attempts": len(rec["attempts"]),
        "direct_max_strain": rec["attempts"][0]["max_dl"],
        "direct_seconds": rec["attempts"][0].get("wall_seconds"),
        "multistart_seconds": sum(a.get("wall_seconds", 0.0) for a in rec["attempts"]),
    }


def method_summary(method: str, V: int, rows: list[dict], flag: str, seconds: str) -> dict:
    """One (method, V) of ``methods``: networks tried, stress-free, Wilson interval, CPU;
    and how many of the stress-free ones are folded (R_g below FOLDED_RG_OVER_R of the
    built sphere's) rather than polyhedra near the sphere, with the spherical fraction."""
    k = sum(bool(r[flag]) for r in rows)
    lo, hi = wilson_interval(k, len(rows)) if rows else (None, None)
    known = all(r.get("rg_over_R") is not None for r in rows)
    folded = sum(1 for r in rows if r[flag] and (r.get("rg_over_R") or 1.0) < FOLDED_RG_OVER_R)
    ks = k - folded
    slo, shi = wilson_interval(ks, len(rows)) if rows and known else (None, None)
    return {"method": method, "description": METHODS[method], "V": V, "tried": len(rows),
            "stress_free": k, "fraction": k / len(rows) if rows else None, "low": lo,
            "high": hi, "cpu_seconds": float(sum(r[seconds] or 0.0 for r in rows)),
            "folded": folded if known else None,
            "stress_free_spherical": ks if known else None,
            "spherical_low": slo, "spherical_high": shi}


def methods_table(rows: list[dict], method_records: list) -> list[dict]:
    """``direct`` and ``multistart`` from the study's own relaxations, then every run
    method, per V."""
    out = []
    for V in sorted({r["V"] for r in rows}):
        own = [r for r in rows if r["V"] == V]
        # the direct attempt's shape is not kept: its R_g is that of the kept network when
        # the direct attempt is the kept one, else unknown
        direct = [{**r, "direct_ok": r["direct_max_strain"] <= STRESS_FREE_STRAIN,
                   "rg_over_R": r["rg_over_R"] if r["best_attempt"] == 0 else
                   (None if r["direct_max_strain"] <= STRESS_FREE_STRAIN else 1.0)}
                  for r in own]
        out.append(method_summary("direct", V, direct, "direct_ok", "direct_seconds"))
        out.append(method_summary("multistart", V, own, "stress_free", "multistart_seconds"))
    for rec in method_records:
        out.append({**method_summary(rec["method"], rec["V"], rec["rows"], "stress_free",
                                     "cpu_seconds"),
                    "cpu_budget_s": rec["cpu_budget_s"], "options": rec["options"],
                    "seeds": [r["seed"] for r in rec["rows"]],
                    "rg_over_R": [r.get("rg_over_R") for r in rec["rows"]],
                    "defects": [r["defects"] for r in rec["rows"]],
                    **continuation_ends(rec["rows"])})
    return out


def continuation_ends(rows: list[dict]) -> dict:
    """Where each continuation path ended (fraction of the path), how many ended in a fold
    (sigma_min^2 linear in t), the singular values that vanished and the largest seven-fold
    angle sum over 2 pi there; empty for the relaxation methods."""
    if not rows or "path_end" not in rows[0]:
        return {}
    return {"path_end": [r["path_end"] for r in rows],
            "ended_in_fold": sum(bool(r["fold"]["linear"]) for r in rows
                                 if not r["stress_free"]),
            "sigma_vanishing": [r["sigma_vanishing"] for r in rows],
            "self_stress_overlap_over_random": [
                r["self_stress_overlap"] / r["random_overlap"]
                if r.get("self_stress_overlap") is not None else None for r in rows],
            "n7": [r["n7"] for r in rows],
            "seven_fold_angle_sum_max": [max(r["seven_fold_angle_sum_over_2pi"], default=None)
                                         for r in rows]}


def measure(records: dict, options: dict) -> dict:
    from ..analysis.shape import radius_of_gyration

    data, meshes = records.get("data"), records.get("mesh")
    rgs = [radius_of_gyration(d.positions) / radius_of_gyration(m.positions)
           for d, m in zip(data, meshes, strict=True)] if data and meshes else \
        [None] * len(records["relax"])
    rows = [study_row(r, t["topology"], g) for r, t, g in zip(records["relax"], records["topo"],
                                                             rgs, strict=True)]
    by_V = binned_fractions(rows, "V", [(v, v) for v in sorted({r["V"] for r in rows})],
                            "stress_free")
    by_n7 = binned_fractions(rows, "n7", N7_BINS, "stress_free")
    relax = records["relax"]
    methods = methods_table(rows, records.get("methods", []))
    return {"product": NAME, "stress_free_threshold": STRESS_FREE_STRAIN, "by_V": by_V,
            "by_n7": by_n7, "networks": rows, "methods": methods,
            "folded_rg_over_R": FOLDED_RG_OVER_R,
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


def extra_networks(config: dict) -> list[str]:
    """The networks this product builds (beyond the scenes')."""
    return study_networks(config)


def page(data: dict) -> list[str]:
    """Its section of the results page."""
    return ["## Stress-free amorphous networks (`stress_free_study`)", "", *table(
        ["V", "networks", "stress-free", "fraction", "95% interval"],
        [[b["V"], b["networks"], b["stress_free"], b["fraction"],
          f"{b['ci95_low']:.2f}–{b['ci95_high']:.2f}"]
         for b in data["by_V"]]),
        "By method (each within its CPU budget per V):", "", *table(
        ["method", "V", "tried", "stress-free", "95% interval", "of them folded",
         "CPU s"],
        [[m["method"], m["V"], m["tried"], m["stress_free"],
          f"{m['low']:.2f}–{m['high']:.2f}" if m["tried"] else "–", m.get("folded"),
          m["cpu_seconds"]]
         for m in data.get("methods", [])]),
        f"Folded: R_g below {data.get('folded_rg_over_R')} of the built "
        "sphere's (a crumpled state, not a polyhedron near the sphere).", "",
        *[line for m in data.get("methods", []) if m.get("path_end")
          for line in (continuation_line(m), "")]]


def continuation_line(m: dict) -> str:
    """Where a continuation method's paths ended, in one sentence."""
    ends = [e for e, n7 in zip(m["path_end"], m["n7"], strict=True) if e < 1]
    sums = [x for x in m["seven_fold_angle_sum_max"] if x is not None]
    with7 = sum(n > 0 for n in m["n7"])
    return (f"{m['method']} at V = {m['V']}: {m['stress_free']} of {m['tried']} reached every "
            f"spring at rest length ({m['tried'] - with7} of them without seven-fold "
            f"vertices); the other paths ended at {min(ends):.3f} to {max(ends):.3f} of the "
            f"way, {m['ended_in_fold']} of {len(ends)} in a fold (sigma_min^2 linear in t), "
            f"with up to {max(m['sigma_vanishing'])} singular values vanishing and seven-fold "
            f"angle sums up to {max(sums):.4f} x 2 pi." if ends and sums else
            f"{m['method']} at V = {m['V']}: {m['stress_free']} of {m['tried']} reached every "
            "spring at rest length.")


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, readings=readings,
                  page=page, extra_networks=extra_networks, enabled=enabled, paper=PAPER)
"""The product (:class:`springflow.products.base.Product`)."""
