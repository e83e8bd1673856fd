"""Product ``energy_ratio`` (paper Fig. 4 and Sec. III C): E_K/E_P against time, its
late-time value, and the bond-strain law."""

from __future__ import annotations

import numpy as np

from .. import layout
from ..analysis.energy import late_ratio, mean_squared_strain
from ..analysis.modes import soft_modes_explaining
from ..defaults import section
from ..records import net_spec, network_of

NAME = "energy_ratio"
CATEGORY = "Dynamics"
CAPTION = ('E_K/E_P against time (replica means) with the references 1, V/(V-2) and the soft- '
           'mode prediction; late-time mean squared bond strain against Gamma with (V/2E) '
           'Gamma^2 (paper Fig. 4).')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"late_ratio": "V/(V - 2)", "strain_law": "(V/2E) Gamma^2"}
NOTES = ("late_ratio = <E_K>/<E_P> over t >= late_time, error from block averages "
         "(blocks per replica x replicas). predicted_ratio = V/(V-2) (paper); "
         "predicted_ratio_soft_modes treats the Hessian's soft modes (omega^2 below "
         "each threshold) as quartic, <E_P> = kT/4 each. mean_sq_strain = "
         "2<E_P>/(k0 E), exact for uniform springs; it includes the relaxed "
         "network's residual strain (residual_mean_sq_strain).")


def inputs(config: dict) -> dict[str, list[str]]:
    er = config["energy_ratio"]
    return {"series": layout.scene_runs(config, er["series_scene"]),
            "strain": layout.runs_of(config, er["strain_scenes"]),
            "modes": layout.modes_files(layout.scene_networks(config, er["series_scene"]))}


def options(config: dict) -> dict:
    er = section("energy_ratio", config)
    return {"late_time": float(er["late_time"]), "blocks": int(er["blocks"])}


def ratio_case(run, modes: dict, late_time: float, blocks: int) -> dict:
    """The late-time E_K/E_P of one run beside its predictions."""
    t, ek, ep = run.energies()
    lr = late_ratio(t, ek, ep, late_time, blocks)
    m = modes[run["network"]["name"]]
    V, E = run["V"], run["E"]
    return {
        "network": net_spec(run), "name": run["network"]["name"], "V": V, "E": E,
        "gamma": run["disturbance"]["gamma"], "replicas": run["replicas"],
        "late_ratio": lr.mean, "late_ratio_err": lr.error,
        "late_window": [late_time, float(t[-1])],
        "predicted_ratio": V / (V - 2),
        "predicted_ratio_soft_modes": m["predicted_ratio_soft"],
        "soft_modes": m["soft_modes"],
        "deviation_sigma": (lr.mean - V / (V - 2)) / lr.error if lr.error > 0 else None,
        **soft_modes_explaining(lr.mean, V, np.asarray(m["omega2"])),
        "max_rel_energy_error": run["max_rel_energy_error"], "dt": run["dt"],
        "stress_free": run["stress_free"], "residual_energy": run["residual_energy"],
        "residual_over_disturbance": run["residual_over_disturbance"],
        "run": run.path,
    }


def strain_row(run, late_time: float) -> dict:
    """The late-time mean squared bond strain of one run against (V/2E) Gamma^2."""
    t, _, ep = run.energies()
    msq = mean_squared_strain(ep[t >= late_time], run["E"])
    per_rep = msq.mean(axis=0)
    g = run["disturbance"]["gamma"]
    predicted = run["V"] / (2 * run["E"]) * g * g
    return {
        "network": net_spec(run), "name": run["network"]["name"], "V": run["V"],
        "E": run["E"], "gamma": g, "replicas": run["replicas"],
        "mean_sq_strain": float(msq.mean()),
        "mean_sq_strain_err": float(per_rep.std(ddof=1) / np.sqrt(len(per_rep)))
        if len(per_rep) > 1 else None,
        "predicted": predicted,
        "ratio_to_predicted": float(msq.mean()) / predicted,
        "residual_mean_sq_strain": 2 * run["residual_energy"] / run["E"],
        "max_rel_energy_error": run["max_rel_energy_error"], "dt": run["dt"],
        "run": run.path,
    }


def measure(records: dict, options: dict) -> dict:
    late_time, blocks = options["late_time"], options["blocks"]
    modes = {network_of(m.path): dict(m) for m in records["modes"]}
    cases = [ratio_case(run, modes, late_time, blocks) for run in records["series"]]
    strain = [strain_row(run, late_time) for run in records["strain"]]
    series = [(run, *run.energies()) for run in records["series"]]
    return {"product": NAME, "late_time": late_time, "blocks": blocks, "cases": cases,
            "strain_law": strain, "modes": modes, "notes": NOTES,
            "runs": [r.path for r in [*records["series"], *records["strain"]]],
            "_series": series}


def plot(result: dict):
    from ..plotting.energy import plot_energy_ratio

    return plot_energy_ratio(result["_series"], result["cases"], result["strain_law"],
                             result["late_time"])
