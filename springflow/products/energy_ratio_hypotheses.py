"""The hypotheses that could explain the energy_ratio product's late E_K/E_P, each tested
per network against the measured late ratios and the averaging-window scan."""

from __future__ import annotations

import numpy as np

HYPOTHESES = {
    "rigid_body_share": "harmonic vibrations; the rigid-body modes keep their initial "
                        "kinetic energy: late_ratio = predicted_from_rigid_body",
    "zero_modes_quartic": "exactly-zero (omega^2 < 1e-10) vibrational modes are quartic "
                          "(<K> = 2<U>) at every Gamma: a Gamma-independent excess",
    "soft_modes_crossover": "soft non-zero modes act quartic above their crossover Gamma "
                            "(omega^4/(4 c4) from the Hessian): the excess grows from zero "
                            "below the crossovers to the all-quartic value above",
    "incomplete_equilibration": "the slowest modes have not equilibrated within the "
                                "window: the ratio drifts with the averaging window",
}
SIGMAS = 3.0
"""A hypothesis fits a measurement within this many standard errors."""


def _fits(measured: float, err: float, predicted: float) -> bool:
    return abs(measured - predicted) <= SIGMAS * max(err, 1e-12)


def explain(cases: list[dict], windows: list[dict]) -> list[dict]:
    """Each hypothesis of :data:`HYPOTHESES` tested per network against the measured
    late ratios (all Gamma and protocols) and the window scan."""
    out = []
    for name in dict.fromkeys(c["name"] for c in cases):
        own = sorted((c for c in cases if c["name"] == name),
                     key=lambda c: (c["remove_momentum"], c["gamma"]))
        label = {"name": name, "stress_free": own[0]["stress_free"],
                 "max_strain": own[0]["max_strain"]}
        points = [{"gamma": c["gamma"], "remove_momentum": c["remove_momentum"],
                   "late_ratio": c["late_ratio"], "err": c["late_ratio_err"]} for c in own]
        for hyp, key in (("rigid_body_share", "predicted_from_rigid_body"),
                         ("zero_modes_quartic", "predicted_zero_modes_quartic"),
                         ("soft_modes_crossover", "predicted_soft_modes_crossover")):
            pred = [c[key] for c in own]
            fit = [_fits(c["late_ratio"], c["late_ratio_err"], p) for c, p in zip(own, pred,
                                                                                 strict=True)]
            gammas = sorted({c["gamma"] for c in own})
            fits_at = [g for g in gammas
                       if all(f for c, f in zip(own, fit, strict=True) if c["gamma"] == g)]
            out.append({**label, "hypothesis": hyp, "statement": HYPOTHESES[hyp],
                        "predicts": [{**pt, "predicted": p} for pt, p in zip(points, pred,
                                                                             strict=True)],
                        "measured": [{**pt, "sigmas": (pt["late_ratio"] - p) / pt["err"]
                                      if pt["err"] > 0 else None}
                                     for pt, p in zip(points, pred, strict=True)],
                        "fits": f"{sum(fit)} of {len(fit)} cases within {SIGMAS:g} sigma",
                        "fits_at_gamma": fits_at,
                        "fails_at_gamma": [g for g in gammas if g not in fits_at],
                        "supported": bool(all(fit))})
        wins = [w for w in windows if w["name"] == name]
        by = {}
        for w in wins:
            by.setdefault((w["gamma"], w["remove_momentum"]), []).append(w)
        drift = []
        for (g, proto), rows in sorted(by.items()):
            rows.sort(key=lambda r: r["window"])
            if len(rows) < 2:
                continue
            a, b = rows[0], rows[-1]
            err = np.hypot(a["late_ratio_err"], b["late_ratio_err"])
            drift.append({"gamma": g, "remove_momentum": proto, "shortest": a["window"],
                          "longest": b["window"], "ratio_shortest": a["late_ratio"],
                          "ratio_longest": b["late_ratio"],
                          "drift": b["late_ratio"] - a["late_ratio"],
                          "sigmas": (b["late_ratio"] - a["late_ratio"]) / err if err else None})
        out.append({**label, "hypothesis": "incomplete_equilibration",
                    "statement": HYPOTHESES["incomplete_equilibration"],
                    "predicts": "the late ratio changes with the averaging window by more than "
                                f"{SIGMAS:g} sigma",
                    "measured": drift or "no window scan for this network",
                    "supported": bool(drift) and any(abs(d["sigmas"] or 0) > SIGMAS
                                                     for d in drift)})
    return out


def summarize(explanation: list[dict]) -> list[dict]:
    """Per network: at which Gamma each hypothesis fits, and where none does."""
    out = []
    for name in dict.fromkeys(e["name"] for e in explanation):
        own = {e["hypothesis"]: e for e in explanation if e["name"] == name}
        static = [h for h in ("rigid_body_share", "zero_modes_quartic",
                              "soft_modes_crossover") if h in own]
        gammas = sorted({g for h in static for g in own[h]["fits_at_gamma"]
                         + own[h]["fails_at_gamma"]})
        none_fit = [g for g in gammas if all(g in own[h]["fails_at_gamma"] for h in static)]
        eq = own.get("incomplete_equilibration", {})
        parts = [f"{h} fits at Gamma = {', '.join(f'{g:g}' for g in own[h]['fits_at_gamma'])}"
                 if own[h]["fits_at_gamma"] else f"{h} fits at no Gamma" for h in static]
        if eq.get("supported"):
            parts.append("the ratio drifts with the averaging window (incomplete "
                         "equilibration of the slowest modes)")
        elif isinstance(eq.get("measured"), list):
            parts.append("no drift with the averaging window beyond 3 sigma")
        if none_fit:
            parts.append(f"none fits at Gamma = {', '.join(f'{g:g}' for g in none_fit)}: the "
                         "excess there is beyond the soft-mode crossover count (anharmonic, "
                         "large-strain vibrations are not in any of these hypotheses)")
        out.append({"name": name, "stress_free": own[static[0]]["stress_free"],
                    "none_fits_at_gamma": none_fit, "summary": "; ".join(parts)})
    return out


def crossover_model(cases: list[dict], modes: dict, fit_networks: list[str]) -> dict:
    """The collective crossover model (:mod:`springflow.analysis.crossover`) fitted on
    ``fit_networks`` and tested on the other networks' cases; crumpled cases (and those
    whose R_g was not recorded at Gamma >= 0.1, where replicas crumple) are left out of
    both and listed. Each case gains its prediction."""
    from ..analysis.crossover import SIGMAS, fit_crossover, predict, quartic_count

    spectra = {n: np.asarray(m["omega2"], float) for n, m in modes.items()
               if m.get("omega2") and len(m["omega2"]) == 3 * m.get("V", len(m["omega2"]) // 3)}
    excluded = [c for c in cases if c.get("crumpled_replicas")
                or (c.get("crumpled_replicas") is None and c["gamma"] >= 0.1)]
    usable = [c for c in cases if c not in excluded]
    f = fit_crossover(usable, spectra, fit_networks)
    if f is None:
        return {"fitted": False, "note": "needs cases of a fit network and of another one, "
                                         "with their full Hessian spectra"}
    for c in cases:
        if c["name"] in spectra:
            c["quartic_modes_collective"] = quartic_count(spectra[c["name"]], c["gamma"], f.c)
            c["predicted_collective_crossover"] = predict(c, spectra[c["name"]], f.c)
    return {"fitted": True, "model": "N_q(Gamma) = number of Hessian modes with omega^2 < c "
                                     "Gamma, each exactly quartic, the others harmonic",
            "c": f.c, "chi2_fit": f.chi2_fit, "alpha_check": f.alpha_check,
            "c_at_alpha": f.c_at_alpha, "fit_set": f.fit_set, "test_set": f.test_set,
            "held_out": f.test, "held_out_fit": f.held_out_fit, "supported": f.supported,
            "sigmas": SIGMAS,
            "excluded": [{"name": c["name"], "gamma": c["gamma"],
                          "remove_momentum": c["remove_momentum"],
                          "crumpled_replicas": c.get("crumpled_replicas")} for c in excluded]}


CRUMPLED_BELOW = 0.5
"""A replica whose R_g^2/R^2 falls below this in the late window has crumpled (the
crumpling product's collapse threshold): its late ratio is not an equilibrium one."""


def crumpled_replicas(run, late_time: float) -> int | None:
    """How many replicas crumpled (R_g^2/R^2 < :data:`CRUMPLED_BELOW`) by the end of the
    run's late window; None where the run recorded no R_g."""
    if not run.has("rg"):
        return None
    t, y = run.rg2_over_R2()
    return int(np.sum((y[t >= late_time] < CRUMPLED_BELOW).any(axis=0)))


def _quartic_count(mode: dict, gamma: float) -> tuple[int, int]:
    """(exactly-zero vibrational modes, modes quartic at ``gamma`` by their crossover)."""
    zero = max(int(mode.get("zero_modes", 0)), 0)
    cross = np.asarray(mode.get("quartic", {}).get("gamma_crossover", []), float)
    w2 = np.asarray(mode.get("quartic", {}).get("omega2", []), float)
    soft = int(np.count_nonzero((cross < gamma) & (w2 >= mode.get("zero_mode_threshold",
                                                                    1e-10))))
    return zero, zero + soft


def crossover_model_lines(m: dict) -> list[str]:
    """The crossover model's lines of the results page."""
    if not m.get("fitted"):
        return [f"Collective crossover model: not fitted ({m.get('note', 'no data')}).", ""]
    return [f"Collective crossover model ({m['model']}): c = {m['c']:.3g} (k0/m per unit "
            f"Gamma) fitted on {', '.join(m['fit_set'])}; exponent check: alpha = "
            f"{m['alpha_check']:.2f} with c = {m['c_at_alpha']:.3g}; held out "
            f"({', '.join(m['test_set'])}): {m['held_out_fit']}"
            + (" (supported)." if m["supported"] else " (not supported).")
            + f" Left out as not equilibrium runs: {len(m['excluded'])} cases (crumpled "
              "replicas, or Gamma >= 0.1 without an R_g record).", ""]
