"""Product ``stress_free_study``: the fraction of amorphous networks that relax
stress-free, against V and the number of seven-fold vertices."""

from __future__ import annotations

from .. import layout
from ..analysis.stats import binned_fractions
from ..config import study_networks
from ..defaults import N7_BINS, STRESS_FREE_STRAIN
from ..records import net_spec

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
            "topo": layout.mesh_files(names, "topology.json")}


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
    }


def measure(records: dict, options: dict) -> dict:
    rows = [study_row(r, t["topology"]) for r, t in zip(records["relax"], records["topo"],
                                                         strict=True)]
    by_V = binned_fractions(rows, "V", [(v, v) for v in sorted({r["V"] for r in rows})],
                            "stress_free")
    by_n7 = binned_fractions(rows, "n7", N7_BINS, "stress_free")
    relax = records["relax"]
    return {"product": NAME, "stress_free_threshold": STRESS_FREE_STRAIN, "by_V": by_V,
            "by_n7": by_n7, "networks": rows, "runs": [r.path for r in relax],
            "strategy": relax[0]["strategy"] if relax else None}


def plot(result: dict):
    from ..plotting.study import plot_stress_free_study

    return plot_stress_free_study(result["networks"], result["by_V"], result["by_n7"])
