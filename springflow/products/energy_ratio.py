"""Product ``energy_ratio`` (paper Fig. 4 and Sec. III C): E_K/E_P against time, its
late-time value above the relaxed minimum beside the equipartition readings, scans in
Gamma and in the averaging window, the hypotheses that could explain it, and the
bond-strain law.

Every E_P here is E_P - E_min, E_min the spring energy stored in the relaxed network
the run started from (measured by the NVE job from its data file; zero for a stress-free
network). The raw ratio is kept as ``late_ratio_raw``.
"""

from __future__ import annotations

import numpy as np

from .. import layout
from ..analysis.energy import (
    above_minimum,
    equipartition_prediction,
    late_ratio,
    mean_squared_strain,
    rigid_body_prediction,
)
from ..analysis.modes import equipartition_ratio, soft_modes_explaining
from ..analysis.virial import virial_terms
from ..defaults import section
from ..records import net_spec, network_of
from .base import Product, need_scenes, prestress_comparison
from .energy_ratio_hypotheses import (
    HYPOTHESES,
    _quartic_count,
    crossover_model,
    crossover_model_lines,
    crumpled_replicas,
    explain,
    summarize,
)
from .page import label, prestress, table
from .tables.energy_ratio import readings  # its table of readings

NAME = "energy_ratio"
CATEGORY = "Dynamics"
CAPTION = ('E_K/E_P (E_P above the relaxed minimum) against time with its equipartition '
           'readings; the late ratio against Gamma and against the averaging window, with '
           'and without momentum removal; late-time mean squared bond strain against Gamma '
           'with (V/2E) Gamma^2 (paper Fig. 4).')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"late_ratio": "V/(V - 2)", "strain_law": "(V/2E) Gamma^2"}
NOTES = ("late_ratio = <E_K>/<E_P - E_min> over t >= late_time (E_min: the relaxed network's "
         "stored spring energy), error from block averages (blocks per replica x replicas); "
         "late_ratio_raw uses E_P itself. paper_prediction = V/(V-2). "
         "predicted_equipartition: the harmonic ensemble mean for the case's protocol "
         "((V+2)/(V-2) with no momentum removed, V/(V-2) with the linear momentum removed, "
         "1 with linear and angular): the six rigid-body modes keep their initial kinetic "
         "energy K_rb. predicted_per_replica: 1 + 2 K_rb/(E0 - K_rb) from each replica's "
         "measured K_rb; predicted_from_rigid_body pools them as the late ratio does. "
         "mean_sq_strain = 2<E_P - E_min>/(k0 E): the strain the disturbance adds.")
def inputs(config: dict) -> dict[str, list[str]]:
    er = section("energy_ratio", config)
    series = series_scenes(config)
    windows = [er["window_scene"]] if er.get("window_scene") else []
    return {"series": layout.runs_of(config, series),
            "window": layout.runs_of(config, windows),
            "strain": layout.runs_of(config, er["strain_scenes"]),
            "modes": layout.modes_files(layout.scene_networks(config, *series, *windows))}


def series_scenes(config: dict) -> list[str]:
    er = section("energy_ratio", config)
    return list(dict.fromkeys([er["series_scene"], *(er.get("series_scenes") or [])]))


def options(config: dict) -> dict:
    er = section("energy_ratio", config)
    return {"late_time": float(er["late_time"]), "blocks": int(er["blocks"]),
            "series_scene": er["series_scene"], "windows": [float(w) for w in er["windows"]]}


def virial_case(run, late_time: float, t_end: float | None, modes: dict) -> dict | None:
    """The virial identity of one run over its late window (None for a run recorded
    without the virial observables; the series and window scenes write them,
    :data:`springflow.lammps.observables.VIRIAL_READERS`): <K'>/<E_P - E_min> = 1 + A + B,
    each term per replica and pooled, the residual, and the window against the network's
    slowest mode."""
    if "virial" not in (run.get("files") or {}) and "virial" not in run._series:
        return None
    t, ek, ep = run.energies()
    v = run.virial()
    vt = virial_terms(t, ek, ep, v["W"], v["rv"], v["com"], v["vcm"],
                      float(run["replica_mass"]), float(run["minimum_energy"]), late_time,
                      t_end, float(run.get("relaxed_virial") or 0.0))
    slow = (modes.get(run["network"]["name"]) or {}).get("lowest_nonzero_omegas") or [None]
    period = None if not slow[0] else 2 * np.pi / float(slow[0])
    T = vt.window[1] - vt.window[0]
    return {"window": list(vt.window), "samples": vt.samples,
            "ratio": vt.pooled["ratio"], "extension": vt.pooled["extension"],
            "boundary": vt.pooled["boundary"], "force": vt.pooled["force"],
            "residual": vt.pooled["residual"],
            "relaxed_virial": float(run.get("relaxed_virial") or 0.0),
            "per_replica": {"ratio": vt.ratio.tolist(), "extension": vt.extension.tolist(),
                            "boundary": vt.boundary.tolist(), "force": vt.force.tolist(),
                            "residual": vt.residual.tolist()},
            "max_abs_residual": float(np.max(np.abs(vt.residual))),
            "slowest_mode_period": period,
            "window_over_slowest_period": None if period is None else T / period}


VIRIAL_DEFINITION = (
    "<K'>/<E_P - E_min> = 1 + A + B over the late window, exact for phantom springs "
    "(dG/dt = 2K' - sum_b l_b dU_b/dl_b, G = sum m r.v in the centre-of-mass frame): "
    "A = l0<sum(dl - dl0)>/<sum(dl^2 - dl0^2)> the mean bond extension, "
    "B = [G(t2) - G(t1)]/(2T<E_P - E_min>) the boundary term, F = W0/(2<E_P - E_min>) the "
    "relaxed file's residual forces (W0 its virial); residual = ratio - 1 - A - B - F "
    "(integration error and Simpson's quadrature of the sampled averages). At Gamma <= 1e-4 "
    "A and B are each large and cancel: the window is shorter than the slowest modes, "
    "whose linear part enters <sum dl> and G alike")


def virial_summary(cases: list[dict]) -> dict:
    """The identity over every energy case: its terms per case and the largest residual."""
    rows = [{"name": c["name"], "scene": c["scene"], "gamma": c["gamma"],
             "remove_momentum": c["remove_momentum"], "stress_free": c["stress_free"],
             "excess": c["virial_identity"]["ratio"] - 1.0,
             **{k: c["virial_identity"][k] for k in ("extension", "boundary", "force",
                                                     "residual",
                                                     "max_abs_residual", "window",
                                                     "window_over_slowest_period")}}
            for c in cases if c.get("virial_identity")]
    return {"definition": VIRIAL_DEFINITION, "cases": rows,
            "max_abs_residual": max((r["max_abs_residual"] for r in rows), default=None)}


def ratio_case(run, modes: dict, late_time: float, blocks: int,
               t_end: float | None = None) -> dict:
    """The late-time E_K/E_P of one run (E_P above the minimum) beside its predictions."""
    t, ek, ep = run.energies()
    e_min = float(run["minimum_energy"])
    epa = above_minimum(ep, e_min)
    lr = late_ratio(t, ek, epa, late_time, blocks, t_end)
    raw = late_ratio(t, ek, ep, late_time, blocks, t_end)
    sel = (t >= late_time) & (t <= (t_end if t_end is not None else t[-1]))
    per_rep = ek[sel].mean(axis=0) / epa[sel].mean(axis=0)
    m = modes[run["network"]["name"]]
    V, E = run["V"], run["E"]
    g = run["disturbance"]["gamma"]
    proto = run["remove_momentum"]
    k_rb = np.asarray(run["rigid_body_kinetic_energy"], float)
    e0 = np.asarray(run["disturbance_energy"], float)
    per_pred, pooled = rigid_body_prediction(k_rb, e0)
    f = float(k_rb.sum() / (e0 - k_rb).sum())
    zero, quartic = _quartic_count(m, g)
    left = bool(run["left_basin"])
    crumpled = crumpled_replicas(run, late_time)
    vir = virial_case(run, late_time, t_end, modes)
    return {
        "network": net_spec(run), "name": run["network"]["name"], "scene": run["scene"],
        "V": V, "E": E, "gamma": g, "replicas": run["replicas"], "remove_momentum": proto,
        "late_ratio": lr.mean, "late_ratio_err": lr.error, "late_ratio_raw": raw.mean,
        "virial_identity": vir,
        # the boundary term is a sampling error of the window's ratio: with it
        "late_ratio_err_with_boundary": None if vir is None else float(
            np.hypot(lr.error, vir["boundary"])),
        "late_ratio_per_replica": per_rep.tolist(),
        "late_window": [late_time, float(t[sel][-1])],
        "paper_prediction": V / (V - 2),
        "predicted_equipartition": equipartition_prediction(V, proto),
        "predicted_per_replica": per_pred.tolist(),
        "predicted_from_rigid_body": pooled,
        "rigid_fraction": f,
        "predicted_zero_modes_quartic": equipartition_ratio(V, zero, f),
        "predicted_soft_modes_crossover": equipartition_ratio(V, quartic, f),
        "zero_modes": zero, "quartic_modes_at_gamma": quartic,
        "predicted_ratio_soft_modes": {thr: equipartition_ratio(V, c, f)
                                       for thr, c in m["soft_modes"].items()},
        "soft_modes": m["soft_modes"],
        "deviation_sigma_paper": (lr.mean - V / (V - 2)) / lr.error if lr.error > 0 else None,
        "deviation_sigma_rigid_body": (lr.mean - pooled) / lr.error if lr.error > 0 else None,
        **soft_modes_explaining(lr.mean, V, np.asarray(m["omega2"]), f),
        "max_rel_energy_error": run["max_rel_energy_error"], "dt": run["dt"],
        "stress_free": run["stress_free"], "max_strain": run["max_strain"],
        "minimum_energy": e_min, "min_ep_above_minimum": run["min_ep_above_minimum"],
        "left_basin": left,
        "basin_note": ("the run went below its minimum's energy: it left the basin, and its "
                       "ratio is not that of vibrations about the relaxed network") if left
        else "stayed in the relaxed minimum's basin",
        "residual_over_disturbance": run["residual_over_disturbance"],
        "crumpled_replicas": crumpled,
        "run": run.path,
    }



def window_rows(run, late_time: float, windows: list[float], blocks: int) -> list[dict]:
    """The late ratio of one long run over [late_time, late_time + w] for each window w."""
    t, ek, ep = run.energies()
    epa = above_minimum(ep, float(run["minimum_energy"]))
    rows = []
    for w in windows:
        if late_time + w > t[-1] + 1e-9:
            continue
        lr = late_ratio(t, ek, epa, late_time, blocks, late_time + w)
        rows.append({"network": net_spec(run), "name": run["network"]["name"], "V": run["V"],
                     "gamma": run["disturbance"]["gamma"],
                     "remove_momentum": run["remove_momentum"], "window": w,
                     "t_start": late_time, "late_ratio": lr.mean, "late_ratio_err": lr.error,
                     "stress_free": run["stress_free"], "max_strain": run["max_strain"],
                     "run": run.path})
    return rows


def strain_row(run, late_time: float) -> dict:
    """The late-time mean squared bond strain the disturbance adds, against (V/2E) Gamma^2."""
    t, _, ep = run.energies()
    e_min = float(run["minimum_energy"])
    msq = mean_squared_strain(above_minimum(ep[t >= late_time], e_min), run["E"])
    raw = mean_squared_strain(ep[t >= late_time], run["E"])
    per_rep = msq.mean(axis=0)
    g = run["disturbance"]["gamma"]
    predicted = run["V"] / (2 * run["E"]) * g * g
    return {
        "network": net_spec(run), "name": run["network"]["name"], "V": run["V"],
        "E": run["E"], "gamma": g, "replicas": run["replicas"],
        "mean_sq_strain": float(msq.mean()),
        "mean_sq_strain_err": float(per_rep.std(ddof=1) / np.sqrt(len(per_rep)))
        if len(per_rep) > 1 else None,
        "mean_sq_strain_raw": float(raw.mean()),
        "predicted": predicted,
        "ratio_to_predicted": float(msq.mean()) / predicted,
        "residual_mean_sq_strain": 2 * e_min / run["E"],
        "stress_free": run["stress_free"], "max_strain": run["max_strain"],
        "left_basin": bool(run["left_basin"]),
        "crumpled_replicas": crumpled_replicas(run, late_time),
        "max_rel_energy_error": run["max_rel_energy_error"], "dt": run["dt"],
        "run": run.path,
    }


def measure(records: dict, options: dict) -> dict:
    late_time, blocks = options["late_time"], options["blocks"]
    modes = {network_of(m.path): dict(m) for m in records["modes"]}
    cases = [ratio_case(run, modes, late_time, blocks) for run in records["series"]]
    gamma_scan = [{"network": c["network"], "name": c["name"], "V": c["V"],
                   "gamma": c["gamma"], "scene": c["scene"],
                   "remove_momentum": c["remove_momentum"], "late_ratio": c["late_ratio"],
                   "late_ratio_err": c["late_ratio_err"], "window": c["late_window"],
                   "stress_free": c["stress_free"], "max_strain": c["max_strain"],
                   "predicted_from_rigid_body": c["predicted_from_rigid_body"],
                   "predicted_zero_modes_quartic": c["predicted_zero_modes_quartic"],
                   "predicted_soft_modes_crossover": c["predicted_soft_modes_crossover"]}
                  for c in cases]
    window_scan = [row for run in records["window"]
                   for row in window_rows(run, late_time, options["windows"], blocks)]
    window_cases = [ratio_case(run, modes, late_time, blocks) for run in records["window"]]
    strain = [strain_row(run, late_time) for run in records["strain"]]
    series = [(run, *run.energies()) for run in records["series"]
              if run["scene"] == options["series_scene"]]
    first = next((c["name"] for c in cases if c["scene"] == options["series_scene"]), None)
    model = crossover_model(cases, modes, [first] if first else [])
    quartic = {name: {"zero_modes": m.get("zero_modes"),
                      "crossover_gamma_range": [min(m["quartic"]["gamma_crossover"]),
                                                max(m["quartic"]["gamma_crossover"])]
                      if m.get("quartic", {}).get("gamma_crossover") else None,
                      "modes_below": m.get("quartic", {}).get("below"),
                      "lowest_nonzero_omegas": m.get("lowest_nonzero_omegas")}
               for name, m in modes.items()}
    return {"product": NAME, "late_time": late_time, "blocks": blocks, "cases": cases,
            "virial_identity": virial_summary(cases + window_cases),
            "crossover_model": model,
            "gamma_scan": gamma_scan, "window_scan": window_scan,
            "window_cases": window_cases,
            "explanation": (explanation := explain(cases + window_cases, window_scan)),
            "explanation_summary": summarize(explanation),
            "prestress": prestress_comparison(
                [c for c in cases if c["scene"] == options["series_scene"]], "late_ratio",
                ("gamma", "remove_momentum"), "late_ratio_err"),
            "strain_law": strain, "modes": modes, "soft_modes_summary": quartic,
            "hypotheses": HYPOTHESES, "notes": NOTES,
            "runs": [r.path for r in [*records["series"], *records["window"],
                                      *records["strain"]]],
            "_series": series}


def plot(result: dict):
    from ..plotting.energy import plot_energy_ratio

    return plot_energy_ratio(result["_series"], result["cases"], result["strain_law"],
                             result["late_time"], result["gamma_scan"], result["window_scan"])

REPLICA_ROWS = "cases"
"""The rows whose replica counts the report shows beside the statistical claims."""


def check(config: dict) -> None:
    er = config.get("energy_ratio")
    if not er:
        return
    for key, names in (("series_scene", [er["series_scene"]]),
                       ("strain_scenes", er["strain_scenes"]),
                       ("series_scenes", er.get("series_scenes") or []),
                       ("window_scene", [er["window_scene"]] if er.get("window_scene")
                        else [])):
        # plotted against Gamma: uniform disturbances only
        need_scenes(config, f"energy_ratio.{key}", names, ["uniform"], "energies")
    o = section("energy_ratio", config)
    scenes = config["scenes"]
    used = {n for n in [o["series_scene"], *o["strain_scenes"], *(o["series_scenes"] or []),
                        *([o["window_scene"]] if o.get("window_scene") else [])]}
    for n in sorted(used):
        sc = scenes[n]
        every = float(sc["observables"]["energies"])
        if o["late_time"] >= sc["duration"]:
            raise ValueError(f"energy_ratio.late_time = {o['late_time']} is not before the end "
                             f"of scene {n!r} (duration {sc['duration']}): no late window")
        samples = int((sc["duration"] - o["late_time"]) / every)
        if o["blocks"] > samples:
            raise ValueError(f"energy_ratio.blocks = {o['blocks']} is more than the "
                             f"{samples} energy samples of scene {n!r} after late_time "
                             f"{o['late_time']} (cadence {every}): fewer blocks, or a finer "
                             "cadence")
    if o.get("window_scene"):
        every = float(scenes[o["window_scene"]]["observables"]["energies"])
        for w in o["windows"]:
            if w < o["blocks"] * every:
                raise ValueError(f"energy_ratio.windows: {w} is shorter than blocks x the "
                                 f"energy cadence of scene {o['window_scene']!r} "
                                 f"({o['blocks']} x {every})")


def virial_lines(vi: dict | None) -> list[str]:
    """The results page's table of the virial identity, one row per energy case."""
    if not vi or not vi.get("cases"):
        return []
    return [f"The excess term by term (the virial identity: {vi['definition']}); the "
            f"largest residual of any replica: {vi['max_abs_residual']:.2g}.", "",
            *table(["network", "scene", "momentum removed", "Gamma", "ratio - 1",
                    "A (mean extension)", "B (boundary)", "F (residual forces)",
                    "residual (pooled)",
                    "largest replica residual", "window / slowest period"],
                   [[r["name"], r["scene"], r["remove_momentum"], r["gamma"], r["excess"],
                     r["extension"], r["boundary"], r["force"], r["residual"],
                     r["max_abs_residual"],
                     r["window_over_slowest_period"]] for r in vi["cases"]])]


def page(data: dict) -> list[str]:
    """Its section of the results page."""
    er = data
    return ["## E_K/E_P and the bond-strain law (`energy_ratio`)", "",
            "E_P is measured above the relaxed minimum (E_P - E_min); `raw` keeps E_min. "
            "Predictions: the paper's V/(V-2); equipartition for the run's protocol "
            "((V+2)/(V-2) with no momentum removed, 1 with linear and angular momentum "
            "removed); the harmonic prediction from each replica's measured rigid-body "
            "kinetic energy; the soft-mode crossover model (docs/methods.md).", "",
            *table(["network", "stress-free", "momentum removed", "Gamma",
                    "late E_K/(E_P-E_min)", "error", "raw", "V/(V-2)", "equipartition",
                    "rigid-body (measured K_rb)", "soft-mode crossover",
                    "collective crossover", "crumpled replicas", "left basin"],
                   [[label(c["network"]), c["stress_free"], c["remove_momentum"],
                     c["gamma"], c["late_ratio"], c["late_ratio_err"],
                     c["late_ratio_raw"], c["paper_prediction"],
                     c["predicted_equipartition"], c["predicted_from_rigid_body"],
                     c["predicted_soft_modes_crossover"],
                     c.get("predicted_collective_crossover"), c.get("crumpled_replicas"),
                     c["left_basin"]]
                    for c in er["cases"]]),
            *virial_lines(er.get("virial_identity")),
            *crossover_model_lines(er.get("crossover_model") or {}),
            "Late ratio against the averaging window (from t = late_time):", "",
            *table(["network", "Gamma", "window (tau0)", "late ratio", "error"],
                   [[w["name"], w["gamma"], w["window"], w["late_ratio"],
                     w["late_ratio_err"]] for w in er.get("window_scan", [])]),
            "What the data support, per network:", "",
            *[f"- **{e['name']}** ({'stress-free' if e['stress_free'] else 'strained'}): "
              f"{e['summary']}." for e in er.get("explanation_summary", [])], "",
            *prestress(er.get("prestress")),
            *table(["network", "Gamma", "<dl^2>/l0^2 (above E_min)", "raw",
                    "(V/2E) Gamma^2", "ratio"],
                   [[label(s["network"]), s["gamma"], s["mean_sq_strain"],
                     s.get("mean_sq_strain_raw"), s["predicted"], s["ratio_to_predicted"]]
                    for s in er["strain_law"]])]


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, readings=readings,
                  check=check, page=page, replica_rows=REPLICA_ROWS, paper=PAPER)
"""The product (:class:`springflow.products.base.Product`)."""
