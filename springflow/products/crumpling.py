"""Product ``crumpling`` (paper Fig. 3 and Sec. III C): R_g^2/R^2 against time, collapse
times with censoring, Gamma_c per family, snapshots of a crumpling network."""

from __future__ import annotations

from .. import layout, networks
from ..analysis import crumpling as cr
from ..analysis.gamma_c import equal_prefix
from ..defaults import DEFAULTS, DT_CHECK_MARGIN, section
from ..records import net_spec, network_of, provenance
from .base import Product, need_scenes, prestress_comparison
from .page import label, prestress, table
from .tables.crumpling import readings  # its table of readings

NAME = "crumpling"
CATEGORY = "Dynamics"
CAPTION = ('Crumpling transition (paper Fig. 3): R_g^2/R^2 against time, the shape before and '
           'after, Kaplan-Meier median collapse times with 95% intervals against Gamma.')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"tau_c_7_0": {"0.13": 1500, "0.16": 300}, "gamma_c_regular_over_amorphous": 1.2}
_C = DEFAULTS["crumpling"]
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
    scenes = config["crumpling"]["scenes"]
    check = section("crumpling", config)["dt_check"]
    return {"runs": layout.runs_of(config, scenes),
            "mesh": layout.mesh_files([series], "mesh.npz"),
            "meshes": layout.mesh_files(layout.scene_networks(config, *scenes), "mesh.npz"),
            **({"dt_runs": layout.runs_of(config, [check["scene"]])} if check else {})}


LATE = 100.0
"""Bond strain is measured on frames from this time (tau0) until a replica collapses
(R_g^2/R^2 first below the primary tau_c threshold)."""


def rms_bond_strain(run, bonds, threshold: float) -> dict | None:
    """:func:`springflow.analysis.crumpling.rms_bond_strain` of a run's frames from LATE
    until each replica's R_g^2/R^2 first drops below ``threshold``. None without frames.
    (The plateau is not the bound: R_g^2/R^2 fluctuates below 0.9 long before collapse.)"""
    from ..trajectory import frames

    if not run.has("frames"):
        return None
    t_rg, y = run.rg2_over_R2()
    V, R = run["V"], run["replicas"]
    onset = cr.first_below(t_rg, y, threshold)
    return cr.rms_bond_strain(((t, x.reshape(R, V, 3)) for t, _, x in
                               frames(run.universe("frames", positions_only=True), "positions")),
                              bonds, onset, LATE)


def options(config: dict) -> dict:
    c = section("crumpling", config)
    return {"threshold": float(c["threshold"]),
            "thresholds": [float(x) for x in c["thresholds"]],
            "plateau": float(c["plateau"]), "min_replicas": int(c["min_replicas_interval"]),
            "bootstrap": int(c["bootstrap"]), "ratio_bootstrap": int(c["ratio_bootstrap"]),
            "series_network": networks.canonical(c["series_network"], config),
            "snapshot_gamma": c["snapshot_gamma"],
            "dt_check": c["dt_check"] and {"scene": c["dt_check"]["scene"],
                                           "margin": float(c["dt_check"].get("margin",
                                                                        DT_CHECK_MARGIN))}}


DT_NOTE = ("dt_equivalence: the runs of the dt_check scene (same network, Gammas, window and "
           "seeds, another dt) against the crumpling scenes' runs at their dt; tau_c at the "
           "primary threshold; ratio of restricted mean collapse times (test / reference) "
           "with a 90% bootstrap interval; equivalent when the interval, at its Monte "
           "Carlo extent (mc_low, mc_high), lies within 1 +- margin (two one-sided tests "
           "at 5%).")


def common_replicas(arm: dict) -> dict:
    """A dt-check arm whose two sides ran the same first replicas of one design (a
    sequential design stops each side after its own batches) cut to the replicas both
    ran, so that they stay paired; unchanged otherwise."""
    a, b = arm["reference"], arm["test"]
    sa, sb = list(a.get("seeds") or []), list(b.get("seeds") or [])
    n = min(len(sa), len(sb))
    if not n or len(sa) == len(sb) or sa[:n] != sb[:n]:
        return arm
    cut = {side: {**arm[side], "times": arm[side]["times"][:n],
                  "collapsed": arm[side]["collapsed"][:n], "seeds": arm[side]["seeds"][:n]}
           for side in ("reference", "test")}
    return {**arm, **cut, "cut_to_common_replicas": n}


def dt_equivalence(runs, dt_runs, threshold: float, margin: float) -> dict:
    """The dt check: each run of ``dt_runs`` against the run of ``runs`` with its network
    and Gamma (:func:`springflow.analysis.crumpling.dt_equivalence`)."""
    def key(run):
        return run["network"]["name"], round(run["disturbance"]["gamma"], 12)

    ref = {key(r): r for r in runs}
    arms = []
    for run in dt_runs:
        other = ref.get(key(run))
        if other is None:
            continue
        if other["duration"] != run["duration"]:
            raise ValueError(f"dt check {run.path}: window {run['duration']} differs from "
                             f"the reference's {other['duration']} ({other.path})")
        arm = {"gamma": run["disturbance"]["gamma"], "window": run["duration"],
               "network": run["network"]["name"]}
        for side, r in (("reference", other), ("test", run)):
            t, y = r.rg2_over_R2()
            times, collapsed = cr.collapse_times(t, y, threshold)
            arm[side] = {"times": times, "collapsed": collapsed, "seeds": r.get("seeds"),
                         "dt": r["dt"], "run": r.path}
        arms.append(common_replicas(arm))
    if not arms:
        return {"per_gamma": [], "pooled": None, "margin": margin,
                "note": "no run of the dt check shares a network and Gamma with the "
                        "crumpling scenes"}
    out = cr.dt_equivalence(arms, margin=margin)
    for row, arm in zip(out["per_gamma"], sorted(arms, key=lambda a: a["gamma"]), strict=True):
        row["network"] = arm["network"]
        row["runs"] = [arm["reference"]["run"], arm["test"]["run"]]
    out["threshold"] = threshold
    out["note"] = DT_NOTE
    return out


READINGS_NOTE = ("tau_c_by_reading: for each threshold x, the first time R_g^2/R^2 < x; "
                 "onset_to_end: the first crossing of the deepest threshold minus the last "
                 "time before it above the plateau (the duration of the collapse process). "
                 "Each with the paper's statistic (mean and standard deviation over the "
                 "collapsed replicas), the Kaplan-Meier median with its 95% interval and the "
                 "restricted mean (area under the KM survival curve up to the window).")


def collapse_row(run, threshold: float, thresholds: list[float] | None = None,
                 plateau: float = _C["plateau"], bonds=None) -> dict:
    """Collapse times of one run's replicas under every reading and their statistics."""
    t, y = run.rg2_over_R2()
    times, collapsed = cr.collapse_times(t, y, threshold)
    s = cr.km_median(times, collapsed)
    by_reading = cr.tau_c_readings(t, y, sorted(set(thresholds or [threshold]) | {threshold},
                                                reverse=True), plateau, run["duration"])
    deep = cr.deepest_reading(by_reading)
    rd = by_reading.get(deep) if deep else None
    return {"network": net_spec(run), "name": run["network"]["name"],
            "family": networks.family(run["network"]), "V": run["V"],
            "gamma": run["disturbance"]["gamma"], "replicas": run["replicas"],
            "collapsed": int(collapsed.sum()), "window": run["duration"],
            "median_tau_c": s.median, "ci_low": s.ci_low, "ci_high": s.ci_high,
            "fraction_collapsed": float(collapsed.mean()),
            "stress_free": run["stress_free"], "max_strain": run["max_strain"],
            "left_basin": run.get("left_basin"),
            "min_ep_above_minimum_total": run.get("min_ep_above_minimum_total"),
            "tau_c": times.tolist(), "censored": (~collapsed).tolist(),
            "tau_c_by_reading": by_reading,
            # the report's tau_c: the mean duration to the deepest threshold (restricted
            # where replicas outlived the window), the statistic the figure draws
            "tau_c_mean": None if rd is None else {
                **cr.duration_mean(rd["times"], [not x for x in rd["censored"]],
                                   rd["window"]), "threshold": deep},
            "rms_bond_strain": None if bonds is None else rms_bond_strain(run, bonds, threshold),
            "run": run.path}


def snapshots_of(run) -> list[tuple[float, object]]:
    """The undisturbed and the last recorded shape of replica 0 (streams the frames)."""
    from ..trajectory import frames

    V, out, last = run["V"], [], None
    for k, (t, _, x) in enumerate(frames(run.universe("frames", positions_only=True),
                                         "positions")):
        if k == 0:
            out.append((t, x[:V].copy()))
        last = (t, x[:V].copy())
    if last is not None and last[0] != out[0][0]:
        out.append(last)
    return out


def measure(records: dict, options: dict) -> dict:
    threshold = options["threshold"]
    runs = records["runs"]
    bonds = {network_of(m.meta["source"]): m.bonds for m in records.get("meshes", [])
             if "source" in m.meta}
    collapse = [collapse_row(run, threshold, options.get("thresholds"),
                             options.get("plateau", _C["plateau"]),
                             bonds.get(run["network"]["name"]))
                for run in runs]
    gc_rows = []
    keys = list(collapse[0]["tau_c_by_reading"]) if collapse else []
    groups = [("name", n, [c for c in collapse if c["name"] == n])
              for n in dict.fromkeys(c["name"] for c in collapse)]
    # a family pools its networks with the same replicas of each at a Gamma (a sequential
    # design ran more where a network's case was undecided)
    groups += [("family", f, equal_prefix([c for c in collapse if c["family"] == f]))
               for f in sorted({c["family"] for c in collapse})]
    for key_name, value, rows in groups:
        windows = sorted({c["window"] for c in rows})
        for thr in keys:
            res = cr.gamma_c_readings(rows, thr,
                                      options.get("min_replicas", _C["min_replicas_interval"]),
                                      options.get("bootstrap", _C["bootstrap"]))
            for reading, r in res.items():
                gc_rows.append({key_name: value, "reading": reading, "threshold": thr,
                                "window": windows[0] if len(windows) == 1 else windows,
                                **r})
    series = [(run, *run.rg2_over_R2()) for run in runs
              if run["network"]["name"] == options["series_network"]]
    gamma_c = {}
    for fam in sorted({c["family"] for c in collapse}):
        rows = equal_prefix([c for c in collapse if c["family"] == fam])
        gamma_c[fam] = {**cr.gamma_c_by_window(rows),
                        "networks": sorted({c["name"] for c in rows}),
                        "definition": definition(threshold)}
    ratio = None if (end := cr.deepest_reading(keys)) is None else cr.family_ratio(
        collapse, end, bootstrap=options.get("ratio_bootstrap", _C["ratio_bootstrap"]))
    g = options["snapshot_gamma"]
    snap_run = None if g is None else next(
        (r for r, *_ in series if abs(r["disturbance"]["gamma"] - g) < GAMMA_MATCH
         and r.has("frames")), None)
    snapshots = snapshots_of(snap_run) if snap_run is not None else []
    check = options.get("dt_check")
    dt_eq = None if not check else dt_equivalence(runs, records.get("dt_runs", []),
                                                  threshold, check["margin"])
    return {"dt_equivalence": dt_eq, "product": NAME, "threshold": threshold, "collapse": collapse,
            "gamma_c": gamma_c, "definition": definition(threshold),
            "gamma_c_family_ratio": ratio,
            "gamma_c_readings": gc_rows, "readings_note": READINGS_NOTE,
            "prestress": {v: prestress_comparison(collapse, v)
                          for v in ("fraction_collapsed", "median_tau_c")},
            "snapshot_times": [t for t, _ in snapshots], "paper": PAPER,
            "runs": provenance(runs + list(records.get("dt_runs", []))),
            "_series": series, "_snapshots": snapshots, "_snap_run": snap_run,
            "_triangles": records["mesh"][0].triangles if records.get("mesh") else None}


def plot(result: dict):
    from ..plotting.crumpling import plot_crumpling

    return plot_crumpling(result["_series"], result["collapse"], result["_snapshots"],
                          result["threshold"], result["_snap_run"], result.get("_triangles"),
                          result.get("dt_equivalence"), result.get("gamma_c"),
                          result.get("gamma_c_family_ratio"))

REPLICA_ROWS = "collapse"
"""The rows whose replica counts the report shows beside the statistical claims."""


def check(config: dict) -> None:
    from ..checks import resolve_all

    cp = config.get("crumpling")
    if not cp:
        return
    scenes = config.get("scenes") or {}
    need_scenes(config, "crumpling.scenes", cp["scenes"], ["uniform"], "rg")
    thresholds = [cp["threshold"], *section("crumpling", config)["thresholds"]]
    plateau = section("crumpling", config)["plateau"]
    if plateau <= max(thresholds):
        raise ValueError(f"crumpling.plateau = {plateau} must be above every threshold "
                         f"(largest {max(thresholds)}): the onset-to-end duration starts at "
                         "the last time above the plateau, before the collapse")
    deepest = min(cp.get("thresholds") or [cp["threshold"]])
    for n in cp["scenes"]:
        hb = scenes[n].get("halt_below")
        if hb is not None and hb >= cp["threshold"]:
            raise ValueError(f"scenes.{n}.halt_below = {hb} must be below "
                             f"crumpling.threshold = {cp['threshold']}, or collapse "
                             "times are cut off")
        if hb is not None and hb > deepest:
            raise ValueError(f"scenes.{n}.halt_below = {hb} must be <= min("
                             f"crumpling.thresholds) = {deepest}: a run must go on until "
                             "every replica has passed the deepest threshold")
    if dt_check := cp.get("dt_check"):
        _check_dt_check(config, cp, dt_check["scene"])
    resolve_all("crumpling.series_network", [cp["series_network"]], config)
    nets = {networks.canonical(n, config) for sc in cp["scenes"]
            for n in scenes[sc]["networks"]}
    if networks.canonical(cp["series_network"], config) not in nets:
        raise ValueError(f"crumpling.series_network {cp['series_network']!r} is not a "
                         f"network of the crumpling scenes ({sorted(nets)})")


def _check_dt_check(config: dict, cp: dict, name: str) -> None:
    """The dt check's scene runs like with like (the same networks, duration, seed and halt
    as a crumpling scene) but for dt, and is not itself a crumpling scene."""
    scenes = config["scenes"]
    need_scenes(config, "crumpling.dt_check.scene", [name], ["uniform"], "rg")
    if name in cp["scenes"]:
        raise ValueError(f"crumpling.dt_check.scene = {name!r} is one of "
                         "crumpling.scenes: the check's runs would enter tau_c and "
                         "Gamma_c")
    sc = scenes[name]
    nets = set(networks.canonical_list(sc["networks"], config))
    ref = [n for n in cp["scenes"] if nets & set(networks.canonical_list(
        scenes[n]["networks"], config))]
    if not ref:
        raise ValueError(f"crumpling.dt_check.scene = {name!r}: none of its networks "
                         f"{sorted(nets)} is in a crumpling scene")
    for n in ref:
        for k in ("duration", "seed", "halt_below"):
            if scenes[n].get(k) != sc.get(k):
                raise ValueError(f"scenes.{name}.{k} = {sc.get(k)} must equal "
                                 f"scenes.{n}.{k} = {scenes[n].get(k)} (the dt check "
                                 "compares like with like but for dt)")


def page(data: dict) -> list[str]:
    """Its section of the results page."""
    cr = data
    return ["## Crumpling (`crumpling`)", "", *table(
        ["network", "Gamma", "replicas", "collapsed", "KM median tau_c (tau0)", "window"],
        [[label(c["network"]), c["gamma"], c["replicas"], c["collapsed"],
          c["median_tau_c"], c["window"]] for c in cr["collapse"]]), *table(
        ["family", "Gamma_c", "upper bound"],
        [[f, g["gamma_c"], g["upper_bound"]] for f, g in cr["gamma_c"].items()]),
        *[ln for v in (cr.get("prestress") or {}).values() for ln in prestress(v)]]


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, readings=readings,
                  check=check, page=page, replica_rows=REPLICA_ROWS, paper=PAPER)
"""The product (:class:`springflow.products.base.Product`)."""
