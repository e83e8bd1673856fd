"""Dynamical products (paper Sec. III B-D): spectra, crumpling, speed relaxation.

Each function reads run records (``run.json`` of the NVE jobs), measures, plots, and writes
``<product>.{png,pdf,json}``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .analysis import crumpling as cr
from .analysis import spectra as sp
from .analysis import speeds as spd
from .io import write_json
from .lammps.outputs import read_ave_time_vector
from .pipeline import _rel
from .plotting import save_figure


def _load(path: str) -> dict:
    rec = json.loads(Path(path).read_text())
    rec["_path"] = _rel(path)
    return rec


def _net(run: dict) -> dict:
    return {k: v for k, v in run["network"].items() if k != "name"}


def _provenance(runs: list[dict]) -> list[dict]:
    return [{"run": r["_path"], "dt": r["dt"], "max_rel_energy_error": r["max_rel_energy_error"],
             "lammps_version": r["provenance"]["lammps_version"],
             "config_hash": r["provenance"]["config_hash"], "seeds": r["seeds"]} for r in runs]


# ---------------------------------------------------------------- spectra

def kinetic_series(run: dict, replica: int = 0) -> tuple[np.ndarray, np.ndarray]:
    steps, v = read_ave_time_vector(run["files"]["energies"])
    return steps * run["dt"], v[:, replica, 0]


def spectra_product(main_runs: list[str], table_runs: list[str], breathing_runs: list[str],
                    modes: dict, rule: dict, png: str, pdf: str, out_json: str) -> None:
    """The ``spectra`` product (paper Fig. 2 and the omega_M table)."""
    from .plotting.spectra import plot_spectra

    fraction = float(rule.get("fraction", 0.01))
    windows = [float(w) for w in rule.get("windows", [1000, 2000, 5000])]
    loaded = {p: _load(p) for p in [*main_runs, *table_runs, *breathing_runs]}
    cases, panels = [], []
    for path in main_runs:
        run = loaded[path]
        t, ek = kinetic_series(run)
        spec = sp.amplitude_spectrum(t, ek, (0.0, min(1000.0, t[-1])))
        early = sp.amplitude_spectrum(t, ek, (0.0, min(200.0, t[-1])))
        dom = sp.dominant_frequencies(early, count=int(rule.get("dominant", 8)))
        wM = {w: sp.maximum_frequency(sp.amplitude_spectrum(t, ek, (0.0, w)), fraction)
              for w in windows if w <= t[-1] + 1e-9}
        omega_M = wM[max(wM)]
        tmax, T = sp.maxima_separations(t, ek)
        cases.append({"network": _net(run), "name": run["network"]["name"], "V": run["V"],
                      "gamma": run["disturbance"]["gamma"], "omega_M": omega_M,
                      "period_M": 2 * np.pi / omega_M,
                      "omega_M_by_window": {f"{w:g}": v for w, v in wM.items()},
                      "dominant_omegas_0_200": dom.tolist(),
                      "T_i_median": float(np.median(T)), "T_i_mean": float(T.mean()),
                      "residual_over_disturbance": run["residual_over_disturbance"],
                      "max_rel_energy_error": run["max_rel_energy_error"], "run": run["_path"]})
        panels.append((run, t, ek, spec, dom, omega_M, tmax, T))
    table = []
    for path in table_runs:
        run = loaded[path]
        t, ek = kinetic_series(run)
        w = sp.maximum_frequency(sp.amplitude_spectrum(t, ek, (0.0, t[-1])), fraction)
        table.append({"network": _net(run), "name": run["network"]["name"], "V": run["V"],
                      "gamma": run["disturbance"]["gamma"], "omega_M": w,
                      "period_M": 2 * np.pi / w, "window": [0.0, float(t[-1])],
                      "omega_max_hessian": modes.get(run["network"]["name"], {}).get("omega_max"),
                      "run": run["_path"]})
    breathing = []
    for path in breathing_runs:
        run = loaded[path]
        steps, g = read_ave_time_vector(run["files"]["rg"])
        t = steps * run["dt"]
        rg = g[:, 0, 0]
        spec = sp.amplitude_spectrum(t, rg, (0.0, t[-1]))
        omega_g = float(spec.omega[np.argmax(spec.amplitude)])
        m = modes.get(run["network"]["name"], {})
        breathing.append({"network": _net(run), "name": run["network"]["name"],
                          "amplitude": run["disturbance"]["amplitude"], "omega_g": omega_g,
                          "hessian_omegas": m.get("lowest_nonzero_omegas"),
                          "hessian_breathing_rayleigh": m.get("breathing_rayleigh_omega"),
                          "omega_max_hessian": m.get("omega_max"),
                          "t": t.tolist(), "rg": rg.tolist(), "run": run["_path"]})
    fig = plot_spectra(panels, table, breathing)
    save_figure(fig, png, pdf)
    for b in breathing:
        b.pop("t"), b.pop("rg")
    periods = [r["period_M"] for r in table]
    write_json(out_json, {
        "product": "spectra", "cases": cases, "table": table, "breathing": breathing,
        "table_period_M_range": [min(periods), max(periods)] if periods else None,
        "omega_M_rule": (f"omega_M is the highest-frequency peak (scipy.signal.find_peaks, "
                         f"prominence 1% of the largest) of the Hann-windowed amplitude "
                         f"spectrum of E_K(t) over [0, window] whose amplitude is at least "
                         f"{fraction:g} of the largest peak's; reported for the largest window"),
        "paper": {"period_M": "1.4 +- 0.1", "omega_g_7_0": 0.86},
        "runs": _provenance(list(loaded.values())),
    })


# ---------------------------------------------------------------- crumpling

def rg2_series(run: dict) -> tuple[np.ndarray, np.ndarray]:
    """(t, R_g^2/R^2) per replica, R the radius of gyration of the undisturbed network."""
    steps, g = read_ave_time_vector(run["files"]["rg"])
    return steps * run["dt"], (g[:, :, 0] / run["R"]) ** 2


def family_of(run: dict) -> str:
    net = run["network"]
    return "regular" if net["kind"] == "regular" else "amorphous"


def crumpling_product(runs_paths: list[str], threshold: float, series_network: str,
                      snapshot_gamma: float, png: str, pdf: str, out_json: str) -> None:
    """The ``crumpling`` product (paper Fig. 3)."""
    from .plotting.crumpling import plot_crumpling
    from .trajectory import iter_positions

    runs = [_load(p) for p in runs_paths]
    collapse, series = [], []
    for run in runs:
        t, y = rg2_series(run)
        window = run["duration"]
        times, collapsed = cr.collapse_times(t, y, threshold)
        s = cr.km_median(times, collapsed)
        collapse.append({"network": _net(run), "name": run["network"]["name"],
                         "family": family_of(run), "V": run["V"],
                         "gamma": run["disturbance"]["gamma"], "replicas": run["replicas"],
                         "collapsed": int(collapsed.sum()), "window": window,
                         "median_tau_c": s.median, "ci_low": s.ci_low, "ci_high": s.ci_high,
                         "tau_c": times.tolist(), "censored": (~collapsed).tolist(),
                         "run": run["_path"]})
        if run["network"]["name"] == series_network:
            series.append((run, t, y))
    gamma_c = {}
    for fam in sorted({c["family"] for c in collapse}):
        rows = [c for c in collapse if c["family"] == fam]
        out = {}
        for frac in (0.25, 0.5, 1.0):
            gs = sorted({c["gamma"] for c in rows})
            f = []
            for g in gs:
                sel = [c for c in rows if c["gamma"] == g]
                n = sum(c["replicas"] for c in sel)
                k = sum(sum(1 for tc, cen in zip(c["tau_c"], c["censored"], strict=True)
                            if not cen and tc <= frac * c["window"]) for c in sel)
                f.append(k / n)
            out[f"{frac:g}"] = cr.critical_gamma(gs, f)
        gamma_c[fam] = {"gamma_c": out["1"], "by_window_fraction": out,
                        "upper_bound": bool(f and f[0] >= 0.5),
                        "networks": sorted({c["name"] for c in rows})}
    definition = (f"tau_c: first time R_g^2/R^2 < {threshold:g} (R: radius of gyration of the "
                  "undisturbed network; for particles spread uniformly over the surface the "
                  "particle R_g equals the paper's area-weighted R_g). Replicas not collapsed "
                  "by the end of the window are right-censored; medians and 95% intervals are "
                  "Kaplan-Meier (scipy.stats.ecdf). Gamma_c: smallest Gamma at which half of "
                  "the family's replicas collapse within the window (linear interpolation in "
                  "Gamma); by_window_fraction gives it for windows cut to that fraction.")
    for fam in gamma_c.values():
        fam["definition"] = definition
    snapshots = []
    snap_run = next((r for r, *_ in series if abs(r["disturbance"]["gamma"] - snapshot_gamma)
                     < 1e-12 and "frames" in r["files"]), None)
    if snap_run is not None:
        # the undisturbed and the last recorded shape of replica 0, streaming the dump
        V, last = snap_run["V"], None
        for k, (t, _, x) in enumerate(iter_positions(snap_run["data"],
                                                     snap_run["files"]["frames"],
                                                     snap_run["dt"])):
            if k == 0:
                snapshots.append((t, x[:V].copy()))
            last = (t, x[:V].copy())
        if last is not None and last[0] != snapshots[0][0]:
            snapshots.append(last)
    fig = plot_crumpling(series, collapse, snapshots, threshold, snap_run)
    save_figure(fig, png, pdf)
    write_json(out_json, {"product": "crumpling", "threshold": threshold,
                          "collapse": collapse, "gamma_c": gamma_c,
                          "definition": definition,
                          "snapshot_times": [t for t, _ in snapshots],
                          "paper": {"tau_c_7_0": {"0.13": 1500, "0.16": 300},
                                    "gamma_c_regular_over_amorphous": 1.2},
                          "runs": _provenance(runs)})


# ---------------------------------------------------------------- speeds

def speed_relaxation(run: dict, bins: int = 60, late_frames: int = 5) -> dict:
    """delta_f(t) of one run: histograms of all replicas' speeds per frame, f0 the
    Maxwell-Boltzmann fit to the pooled last ``late_frames`` frames.

    Streams the dump twice (memory of one frame): the first pass fixes the bins, the
    second histograms every frame.
    """
    from .trajectory import iter_velocities

    def speeds():
        for t, _, v in iter_velocities(run["data"], run["files"]["velocities"], run["dt"]):
            yield t, np.linalg.norm(v, axis=1)

    times, top = [], 0.0
    for t, sp_ in speeds():
        times.append(t)
        top = max(top, float(np.quantile(sp_, 0.999)))
    times = np.array(times)
    edges = np.linspace(0.0, 1.1 * top, bins + 1)
    c = 0.5 * (edges[1:] + edges[:-1])
    w = np.diff(edges)
    first_late = len(times) - late_frames
    dens, late_counts, late_n, late_v2 = [], np.zeros(bins), 0, 0.0
    for k, (_, sp_) in enumerate(speeds()):
        dens.append(spd.speed_density(sp_, edges))
        if k >= first_late:
            late_counts += np.histogram(sp_, bins=edges)[0]
            late_n += len(sp_)
            late_v2 += float(np.sum(sp_ * sp_))
    f_last = late_counts / (late_n * w)
    A, vp = spd.fit_maxwell_boltzmann(c, f_last)
    f0 = spd.maxwell_boltzmann(c, A, vp)
    df = np.array([spd.delta_f(d, f0, w) for d in dens])
    return {"times": times, "delta_f": df, "v_p": vp, "A": A, "centres": c,
            "f0": f0, "f_first": dens[0], "f_last": f_last,
            "relaxation_time": spd.relaxation_time(times, df),
            "v_p_equipartition": float(np.sqrt(2 * late_v2 / late_n / 3))}


def speeds_product(runs_paths: list[str], kind: str, png: str, pdf: str,
                   out_json: str) -> None:
    """``speeds`` (uniform starts, paper Fig. 5) or ``speeds_gaussian`` (Appendix, Fig. 6)."""
    from .plotting.speeds import plot_speeds

    runs = [_load(p) for p in runs_paths]
    results, cases = [], []
    for run in runs:
        r = speed_relaxation(run)
        results.append((run, r))
        d = run["disturbance"]
        case = {"network": _net(run), "name": run["network"]["name"], "V": run["V"],
                "replicas": run["replicas"], "v_p": r["v_p"],
                "v_p_equipartition": r["v_p_equipartition"],
                "relaxation_time": r["relaxation_time"],
                "delta_f_initial": float(r["delta_f"][0]),
                "delta_f_final": float(r["delta_f"][-1]), "run": run["_path"]}
        case.update({"gamma": d["gamma"]} if d["kind"] == "uniform"
                    else {"mu": d["mu"], "sigma": d["sigma"]})
        cases.append(case)
    fig = plot_speeds(results, kind)
    save_figure(fig, png, pdf)
    write_json(out_json, {
        "product": "speeds" if kind == "uniform" else "speeds_gaussian", "cases": cases,
        "definition": ("f_t: histogram density of the speeds of all particles of all "
                       "replicas at time t; f0 = A v^2 exp(-v^2/v_p^2) fitted (least squares) "
                       "to the pooled last five frames; delta_f = int (f_t - f0)^2 dv / int "
                       "f0^2 dv; relaxation_time: first time delta_f falls to floor + "
                       "(delta_f(0) - floor)/e, floor the median delta_f of the last quarter"),
        "paper": {"v_p": "15.99 (10,0) and 15.96 (amorphous) at Gamma = 0.1, units not "
                  "stated", "relaxation_time": "about 1 tau0"},
        "runs": _provenance(runs)})
