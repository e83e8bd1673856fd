"""Product ``spectra`` (paper Fig. 2 and Sec. III B): spectra of E_K(t), the period of
omega_M over networks and Gamma, and the breathing mode."""

from __future__ import annotations

import numpy as np

from .. import layout
from ..analysis import spectra as sp
from ..defaults import SPECTRA_DOMINANT, section
from ..records import net_spec, network_of, provenance
from .base import Product, need_scenes, prestress_comparison
from .page import label, prestress, table
from .tables.spectra import readings  # its table of readings

NAME = "spectra"
CATEGORY = "Dynamics"
CAPTION = ('Kinetic-energy spectra (paper Fig. 2): E_K(t), its Fourier amplitude with the '
           'dominant early frequencies and omega_M, separations T_i of adjacent maxima; the '
           'period of omega_M over networks and Gamma; the breathing mode.')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"period_M": "1.4 +- 0.1", "omega_g_7_0": 0.86}
MAIN_WINDOW = 1000.0
"""E_K spectrum shown in the main panels: [0, MAIN_WINDOW] (tau0)."""
EARLY_WINDOW = 200.0
"""Dominant early frequencies: from [0, EARLY_WINDOW] (tau0)."""


def omega_M_rule(fraction: float) -> str:
    return (f"omega_M is the highest-frequency peak (scipy.signal.find_peaks, "
            f"prominence 1% of the largest) of the Hann-windowed amplitude "
            f"spectrum of E_K(t) over [0, window] whose amplitude is at least "
            f"{fraction:g} of the largest peak's; reported for the largest window")


def inputs(config: dict) -> dict[str, list[str]]:
    s = config["spectra"]
    return {"main": layout.scene_runs(config, s["main_scene"]),
            "table": layout.scene_runs(config, s["table_scene"]),
            "breathing": layout.scene_runs(config, s["breathing_scene"]),
            # the table needs only omega_max, which each NVE job measured (sparse eigsh):
            # dense normal modes only for the breathing networks
            "modes": layout.modes_files(layout.scene_networks(config, s["breathing_scene"]))}


def options(config: dict) -> dict:
    s = section("spectra", config)
    return {"fraction": float(s["fraction"]), "windows": [float(w) for w in s["windows"]],
            "fractions": [float(f) for f in s["fractions"]], "dominant": SPECTRA_DOMINANT}


WEIGHT_EDGES = (0.9, 0.99, 0.999)
"""Fractions of the spectral weight whose edge each table row records (0.99 the reading
the claims use; the others show how it moves with the fraction)."""


def by_cut(spec, fractions: list[float]) -> dict:
    """omega_M of one spectrum for each amplitude cut (keyed "0.01", "0.05", ...)."""
    return {f"{f:g}": sp.maximum_frequency(spec, f) for f in fractions}


def main_case(run, fraction: float, windows: list[float], dominant: int,
              fractions: list[float] | None = None):
    """omega_M of one run for each window, the early dominant frequencies and the
    separations T_i of the maxima of E_K."""
    t, ek = run.kinetic()
    spec = sp.amplitude_spectrum(t, ek, (0.0, min(MAIN_WINDOW, t[-1])))
    early = sp.amplitude_spectrum(t, ek, (0.0, min(EARLY_WINDOW, t[-1])))
    dom = sp.dominant_frequencies(early, count=dominant)
    wM = {w: sp.maximum_frequency(sp.amplitude_spectrum(t, ek, (0.0, w)), fraction)
          for w in windows if w <= t[-1] + 1e-9}
    omega_M = wM[max(wM)]
    full = sp.amplitude_spectrum(t, ek, (0.0, max(wM)))
    tmax, T = sp.maxima_separations(t, ek)
    sampling = float(np.median(np.diff(t)))
    case = {"network": net_spec(run), "name": run["network"]["name"], "V": run["V"],
            "gamma": run["disturbance"]["gamma"], "omega_M": omega_M,
            "period_M": 2 * np.pi / omega_M,
            "omega_M_by_window": {f"{w:g}": v for w, v in wM.items()},
            "dominant_omegas_0_200": dom.tolist(),
            "T_i_median": float(np.median(T)), "T_i_mean": float(T.mean()),
            "omega_M_by_cut": by_cut(full, fractions or [fraction]),
            "omega_M_from_T_i": {**sp.omega_from_separations(T), "sampling": sampling,
                                 "fine_enough": sampling <= 0.01 + 1e-12,
                                 "definition": "2 pi / median T_i (and / 5th percentile), "
                                               "maxima placed by parabolic interpolation"},
            "residual_over_disturbance": run["residual_over_disturbance"],
            "max_rel_energy_error": run["max_rel_energy_error"], "run": run.path}
    return case, (run, t, ek, spec, dom, omega_M, tmax, T)


def table_row(run, fraction: float, modes: dict, fractions: list[float] | None = None) -> dict:
    """omega_M of one run over its whole window (and for each amplitude cut)."""
    t, ek = run.kinetic()
    spec = sp.amplitude_spectrum(t, ek, (0.0, t[-1]))
    w = sp.maximum_frequency(spec, fraction)
    cuts = by_cut(spec, fractions or [fraction])
    return {"network": net_spec(run), "name": run["network"]["name"], "V": run["V"],
            "gamma": run["disturbance"]["gamma"], "omega_M": w,
            "period_M": 2 * np.pi / w, "window": [0.0, float(t[-1])],
            "omega_M_by_cut": cuts,
            "period_M_by_cut": {k: 2 * np.pi / v for k, v in cuts.items()},
            "omega_max_hessian": run["omega_max"],
            # a top without an amplitude cut: the frequency under which a stated fraction
            # of the spectral weight lies, beside the small-Gamma bound 2 omega_max
            "omega_weight_edge": {f"{q:g}": sp.weight_edge(spec, q) for q in WEIGHT_EDGES},
            "two_omega_max": 2.0 * float(run["omega_max"]),
            "stress_free": run["stress_free"], "max_strain": run["max_strain"],
            "run": run.path}


def breathing_row(run, modes: dict) -> dict:
    """omega_g: the highest peak of the spectrum of R_g(t) after a radial start."""
    t, rg_all = run.rg()
    rg = rg_all[:, 0]
    spec = sp.amplitude_spectrum(t, rg, (0.0, t[-1]))
    m = modes.get(run["network"]["name"], {})
    half_ek = None
    if run.has("energies"):
        te, ek = run.kinetic()
        es = sp.amplitude_spectrum(te, ek, (0.0, te[-1]))
        half_ek = float(es.omega[np.argmax(es.amplitude)]) / 2  # E_K oscillates at 2 omega
    return {"network": net_spec(run), "name": run["network"]["name"],
            "amplitude": run["disturbance"]["amplitude"],
            "omega_g": float(spec.omega[np.argmax(spec.amplitude)]),
            # the spectrum's line spacing 2 pi / T: the resolution of omega_g
            "omega_resolution": float(2 * np.pi / t[-1]) if t[-1] > 0 else None,
            "omega_from_ek_spectrum": half_ek,
            "ek_line": None if half_ek is None else 2 * half_ek,
            # a continuum thin shell of the triangular network (2D Young modulus 2 k0/sqrt 3,
            # Poisson ratio 1/3, mass density 2 m/(sqrt 3 l0^2)): omega^2 = 3 k0 l0^2/(m R^2)
            "R": run["R"], "omega_continuum_shell": float(np.sqrt(3.0) / run["R"]),
            "hessian_radial_modes": m.get("radial_overlap"),
            "hessian_omegas": m.get("lowest_nonzero_omegas"),
            "hessian_breathing_rayleigh": m.get("breathing_rayleigh_omega"),
            "omega_max_hessian": m.get("omega_max"), "run": run.path,
            "_t": t.tolist(), "_rg": rg.tolist()}


def measure(records: dict, options: dict) -> dict:
    fraction = options["fraction"]
    modes = {network_of(m.path): dict(m) for m in records["modes"]}
    cases, panels = [], []
    for run in records["main"]:
        case, panel = main_case(run, fraction, options["windows"], options["dominant"],
                                options.get("fractions"))
        cases.append(case)
        panels.append(panel)
    table = [table_row(run, fraction, modes, options.get("fractions"))
             for run in records["table"]]
    breathing = [breathing_row(run, modes) for run in records["breathing"]]
    periods = [r["period_M"] for r in table]
    runs = list({id(r): r for g in ("main", "table", "breathing") for r in records[g]}.values())
    return {
        "product": NAME, "cases": cases, "table": table,
        "breathing": [{k: v for k, v in b.items() if not k.startswith("_")}
                      for b in breathing],
        "table_period_M_range": [min(periods), max(periods)] if periods else None,
        "omega_M_rule": omega_M_rule(fraction), "paper": PAPER,
        "prestress": prestress_comparison(table, "period_M"),
        "runs": provenance(runs),
        "_panels": panels, "_breathing": breathing,
    }


def plot(result: dict):
    from ..plotting.spectra import plot_spectra

    breathing = [{**b, "t": b["_t"], "rg": b["_rg"]} for b in result["_breathing"]]
    return plot_spectra(result["_panels"], result["table"], breathing)


def check(config: dict) -> None:
    sp = config.get("spectra")
    if not sp:
        return
    need_scenes(config, "spectra.main_scene", [sp["main_scene"]], ["uniform"], "energies")
    need_scenes(config, "spectra.table_scene", [sp["table_scene"]], ["uniform"], "energies")
    need_scenes(config, "spectra.breathing_scene", [sp["breathing_scene"]], ["breathing"],
                "rg")


def _closest_to_paper(rows: list[dict], paper: float = 0.86) -> list[str]:
    """The omega_g reading nearest the paper's 0.86, from the rows shown."""
    keys = {"omega_g": "R_g spectrum", "hessian_breathing_rayleigh": "Rayleigh quotient",
            "omega_from_ek_spectrum": "E_K line / 2", "ek_line": "E_K line",
            "omega_continuum_shell": "continuum shell"}
    vals = [(abs(b[k] - paper), v, b[k], b["amplitude"]) for b in rows for k, v in keys.items()
            if b.get(k) is not None]
    if not vals:
        return []
    _, what, x, amp = min(vals)
    return [f"The reading nearest the paper's omega_g = {paper:g}: {what} = {x:.3g} (radial "
            f"amplitude {amp:g} l0).", ""]


def page(data: dict) -> list[str]:
    """Its section of the results page."""
    return ["## Spectra (`spectra`)", "", *table(
        ["network", "Gamma", "omega_M (1/tau0)", "period (tau0)"],
        [[label(r["network"]), r["gamma"], r["omega_M"], r["period_M"]]
         for r in data["table"]]), *table(
        ["network", "amplitude", "omega_g (1/tau0)", "Rayleigh quotient of the breathing mode",
         "E_K line / 2", "E_K line", "continuum shell sqrt(3)/R"],
        [[label(b["network"]), b["amplitude"], b["omega_g"],
          b["hessian_breathing_rayleigh"], b.get("omega_from_ek_spectrum"), b.get("ek_line"),
          b.get("omega_continuum_shell")] for b in data["breathing"]]),
        *_closest_to_paper(data["breathing"]),
        *prestress(data.get("prestress"))]


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, readings=readings,
                  check=check, page=page, paper=PAPER)
"""The product (:class:`springflow.products.base.Product`)."""
