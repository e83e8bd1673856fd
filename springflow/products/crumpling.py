"""Product ``crumpling`` (paper Fig. 3 and Sec. III C): R_g^2/R^2 against time, collapse
times with censoring, Gamma_c per family, snapshots of a crumpling network."""

from __future__ import annotations

from .. import layout, networks
from ..analysis import crumpling as cr
from ..defaults import section
from ..records import net_spec, provenance
from .base import prestress_comparison

NAME = "crumpling"
CATEGORY = "Dynamics"
CAPTION = ('Crumpling transition (paper Fig. 3): R_g^2/R^2 against time, the shape before and '
           'after, Kaplan-Meier median collapse times with 95% intervals against Gamma.')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"tau_c_7_0": {"0.13": 1500, "0.16": 300}, "gamma_c_regular_over_amorphous": 1.2}
GAMMA_MATCH = 1e-12
"""Two Gammas closer than this are the same (snapshot selection)."""


def definition(threshold: float) -> str:
    return (f"tau_c: first time R_g^2/R^2 < {threshold:g} (R: radius of gyration of the "
            "undisturbed network; for particles spread uniformly over the surface the "
            "particle R_g equals the paper's area-weighted R_g). Replicas not collapsed "
            "by the end of the window are right-censored; medians and 95% intervals are "
            "Kaplan-Meier (scipy.stats.ecdf). Gamma_c: smallest Gamma at which half of "
            "the family's replicas collapse within the window (linear interpolation in "
            "Gamma); by_window_fraction gives it for windows cut to that fraction.")


def inputs(config: dict) -> dict[str, list[str]]:
    series = networks.canonical(config["crumpling"]["series_network"], config)
    return {"runs": layout.runs_of(config, config["crumpling"]["scenes"]),
            "mesh": layout.mesh_files([series], "mesh.npz")}


def options(config: dict) -> dict:
    c = section("crumpling", config)
    return {"threshold": float(c["threshold"]),
            "series_network": networks.canonical(c["series_network"], config),
            "snapshot_gamma": c["snapshot_gamma"]}


def collapse_row(run, threshold: float) -> dict:
    """Collapse times of one run's replicas and their Kaplan-Meier median."""
    t, y = run.rg2_over_R2()
    times, collapsed = cr.collapse_times(t, y, threshold)
    s = cr.km_median(times, collapsed)
    return {"network": net_spec(run), "name": run["network"]["name"],
            "family": networks.family(run["network"]), "V": run["V"],
            "gamma": run["disturbance"]["gamma"], "replicas": run["replicas"],
            "collapsed": int(collapsed.sum()), "window": run["duration"],
            "median_tau_c": s.median, "ci_low": s.ci_low, "ci_high": s.ci_high,
            "fraction_collapsed": float(collapsed.mean()),
            "stress_free": run["stress_free"], "max_strain": run["max_strain"],
            "left_basin": run.get("left_basin"),
            "min_ep_above_minimum_total": run.get("min_ep_above_minimum_total"),
            "tau_c": times.tolist(), "censored": (~collapsed).tolist(), "run": run.path}


def snapshots_of(run) -> list[tuple[float, object]]:
    """The undisturbed and the last recorded shape of replica 0 (streams the frames)."""
    from ..trajectory import frames

    V, out, last = run["V"], [], None
    for k, (t, _, x) in enumerate(frames(run.universe("frames"), "positions")):
        if k == 0:
            out.append((t, x[:V].copy()))
        last = (t, x[:V].copy())
    if last is not None and last[0] != out[0][0]:
        out.append(last)
    return out


def measure(records: dict, options: dict) -> dict:
    threshold = options["threshold"]
    runs = records["runs"]
    collapse = [collapse_row(run, threshold) for run in runs]
    series = [(run, *run.rg2_over_R2()) for run in runs
              if run["network"]["name"] == options["series_network"]]
    gamma_c = {}
    for fam in sorted({c["family"] for c in collapse}):
        rows = [c for c in collapse if c["family"] == fam]
        gamma_c[fam] = {**cr.gamma_c_by_window(rows),
                        "networks": sorted({c["name"] for c in rows}),
                        "definition": definition(threshold)}
    g = options["snapshot_gamma"]
    snap_run = None if g is None else next(
        (r for r, *_ in series if abs(r["disturbance"]["gamma"] - g) < GAMMA_MATCH
         and r.has("frames")), None)
    snapshots = snapshots_of(snap_run) if snap_run is not None else []
    return {"product": NAME, "threshold": threshold, "collapse": collapse,
            "gamma_c": gamma_c, "definition": definition(threshold),
            "prestress": {v: prestress_comparison(collapse, v)
                          for v in ("fraction_collapsed", "median_tau_c")},
            "snapshot_times": [t for t, _ in snapshots], "paper": PAPER,
            "runs": provenance(runs),
            "_series": series, "_snapshots": snapshots, "_snap_run": snap_run,
            "_triangles": records["mesh"][0].triangles if records.get("mesh") else None}


def plot(result: dict):
    from ..plotting.crumpling import plot_crumpling

    return plot_crumpling(result["_series"], result["collapse"], result["_snapshots"],
                          result["threshold"], result["_snap_run"], result.get("_triangles"))
