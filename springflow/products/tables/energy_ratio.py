"""The energy_ratio product's readings: the late E_K/(E_P - E_min) of each network, Gamma
and protocol, against the paper's V/(V - 2) and each prediction, and the bond-strain law."""

from __future__ import annotations

import numpy as np

from ... import networks
from . import collect, reference, row

RATIO_BAND = 0.01
"""The band of the readings judged against a prediction of the late ratio (the E_K/E_P
claims' own band: 'approaches unity')."""
STRAIN_LAW_MIN_GAMMA = 0.01
"""The primary strain-law reading pools the runs with Gamma >= this (below, harmonic)."""


def identity_terms(c: dict) -> str:
    """The excess of a case as the virial identity splits it, in words (empty for a case
    recorded without the virial observables)."""
    v = c.get("virial_identity")
    if not v:
        return ""
    return (f"; by the exact virial identity <K'>/<E_P - E_min> = 1 + A + B over "
            f"[{v['window'][0]:g}, {v['window'][1]:g}] tau0: {v['ratio']:.4f} = 1 + "
            f"{v['extension']:.4f} (A, the mean bond extension) + {v['boundary']:.4f} (B, "
            f"the boundary term [G]/(2T<E_P - E_min>))"
            + (f" + {v['force']:.2g} (F, the relaxed file's residual forces)"
               if v.get("force") else "")
            + f", residual {v['residual']:.1e}; the "
            f"window is {v['window_over_slowest_period'] or float('nan'):.3g} periods of the "
            "slowest mode")


def _at(c: dict) -> dict:
    return {"network": c["name"], "gamma": c["gamma"],
            "remove_momentum": c.get("remove_momentum", "none"),
            "family": networks.family(c["network"])}


def _ref(value: float, what: str) -> dict:
    return reference(value, what, "abs", RATIO_BAND)


def _primary(c: dict) -> dict:
    state = "stress-free" if c["stress_free"] else (
        f"STRAINED (max strain {100 * c['max_strain']:.2g}%; no stress-free network of this "
        "V exists in the run)")
    with_b = c.get("late_ratio_err_with_boundary")  # the boundary term is a sampling error
    return row("late_ratio", "late", c["late_ratio"],
               c["late_ratio_err"] if with_b is None else with_b,
               f"{c['name']}, {state}, Gamma = {c['gamma']:g}, <E_K>/<E_P - E_min> (no "
               "momentum removed; " + ("uncertainty: block error" if with_b is None else
                                       "uncertainty: block error and the boundary term B in "
                                       "quadrature") + ")" + identity_terms(c),
               setup="paper", stress_free=bool(c["stress_free"]), **_at(c))


def late_ratio(data: dict, products: dict) -> list[dict]:
    """Per case: the late ratio (its uncertainty the block error and the boundary term B),
    with the block error alone, against each equipartition reading and the per-replica
    harmonic prediction, raw, against the rejected crossover model; a momentum-removed
    case against its own equipartition value."""
    out = []
    model = data.get("crossover_model") or {}
    for c in data["cases"]:
        at = _at(c)
        r, e = c["late_ratio"], c["late_ratio_err"]
        if at["remove_momentum"] != "none":
            out.append(row("late_ratio", "momentum_removed", r, e,
                           "linear and angular momentum removed, against 1 (harmonic)",
                           reference=_ref(c["predicted_equipartition"],
                                          "equipartition, protocol"), **at))
            continue
        out.append(_primary(c))
        if c.get("virial_identity"):
            out.append(row("late_ratio", "block_error", r, e, "the late ratio with its block "
                           "error alone (the boundary term B left out)", **at))
        out += [row("late_ratio", "vs_equipartition", r, e, "same runs, against the "
                    "equipartition value for no momentum removal (V + 2)/(V - 2)",
                    reference=_ref(c["predicted_equipartition"], "equipartition, protocol"),
                    **at),
                row("late_ratio", "vs_rigid_body", r, e, "same runs, against 1 + 2 K_rb/(E0 "
                    "- K_rb) from each replica's measured rigid-body kinetic energy",
                    reference=_ref(c["predicted_from_rigid_body"],
                                   "per-replica harmonic prediction"), **at),
                row("late_ratio", "raw", c["late_ratio_raw"], e, "raw <E_K>/<E_P> (E_P with "
                    "the energy stored in the relaxed network)",
                    reference=_ref(c["paper_prediction"], "paper"), **at)]
        if c.get("predicted_collective_crossover") is not None and model.get("fitted"):
            out.append(_crossover(c, model, at))
    return out + _long_runs(data) + _harmonic_regime(data) + _stress_free_twins(data)


def _crossover(c: dict, model: dict, at: dict) -> dict:
    role = "fitted on" if c["name"] in model["fit_set"] else "held out from the fit on"
    return row("late_ratio", "crossover_model", c["late_ratio"], c["late_ratio_err"],
               f"rejected alternative, the collective crossover model (chi^2 of its fit "
               f"{model.get('chi2_fit', float('nan')):.4g}): {c['quartic_modes_collective']} "
               f"modes with omega^2 < c Gamma quartic, c = {model['c']:.3g} ({role} "
               f"{', '.join(model['fit_set'])}; held out: {model['held_out_fit']})",
               reference=reference(c["predicted_collective_crossover"],
                                   "collective crossover model", "abs", 0.0), **at)


def _long_runs(data: dict) -> list[dict]:
    """The long runs over several periods of the slowest mode (1 + A + B there): the
    paper's setup, a window long enough for the boundary term to fade."""
    out = []
    for w in data.get("window_cases") or []:
        if w.get("remove_momentum", "none") == "none" and w.get("virial_identity"):
            v = w["virial_identity"]
            out.append(row("late_ratio", f"long_run:{w['scene']}", w["late_ratio"],
                           w["late_ratio_err_with_boundary"],
                           f"the long run ({w['scene']}) over [{v['window'][0]:g}, "
                           f"{v['window'][1]:g}] tau0, {v['window_over_slowest_period']:.3g} "
                           f"periods of the slowest mode: 1 + A + B = 1 + "
                           f"{v['extension']:.4f} + {v['boundary']:.4f} (block error and B in "
                           "quadrature)", setup="paper", **_at(w)))
    return out


def _harmonic_regime(data: dict) -> list[dict]:
    """Each network's smallest Gamma against the per-replica harmonic prediction."""
    out = []
    for name in dict.fromkeys(c["name"] for c in data["cases"]):
        own = sorted((x for x in data["cases"] if x["name"] == name
                      and x.get("remove_momentum", "none") == "none"), key=lambda x: x["gamma"])
        if own:
            lo = own[0]
            out.append(row("late_ratio", "harmonic_regime", lo["late_ratio"],
                           lo["late_ratio_err"], f"harmonic regime: Gamma = {lo['gamma']:g}, "
                           "against the per-replica harmonic prediction",
                           reference=_ref(lo["predicted_from_rigid_body"],
                                          "per-replica harmonic prediction"), **_at(lo)))
    return out


def _stress_free_twins(data: dict) -> list[dict]:
    """Per Gamma, the stress-free amorphous networks against V/(V - 2) (beside a strained
    amorphous network of the same Gamma)."""
    out = []
    for sf in data["cases"]:
        if networks.family(sf["network"]) == "amorphous" and sf["stress_free"] and \
                sf.get("remove_momentum", "none") == "none":
            out.append(row("late_ratio", "stress_free_amorphous", sf["late_ratio"],
                           sf["late_ratio_err"], f"a stress-free amorphous network "
                           f"({sf['name']}, V = {sf['V']}), Gamma = {sf['gamma']:g}, against "
                           "V/(V - 2)", reference=_ref(sf["paper_prediction"], "paper"),
                           **_at(sf)))
    return out


def farthest(data: dict, products: dict) -> list[dict]:
    """The late ratio farthest from 1 over every network and Gamma (no momentum removed):
    the paper's "regardless of" read as a statement about all of them."""
    cases = [c for c in data["cases"] if c.get("remove_momentum", "none") == "none"]
    if not cases:
        return []
    far = max(cases, key=lambda c: abs(c["late_ratio"] - 1.0))
    fams = sorted({networks.family(c["network"]) for c in cases})
    return [row("late_ratio", "farthest_from_1", far["late_ratio"], far["late_ratio_err"],
                f"farthest from 1 of {len(cases)} late ratios ({', '.join(fams)}, V "
                f"{min(c['V'] for c in cases)} to {max(c['V'] for c in cases)}, Gamma "
                f"{min(c['gamma'] for c in cases):g} to {max(c['gamma'] for c in cases):g}): "
                f"{far['name']} at Gamma = {far['gamma']:g}", n=len(cases), setup="paper")]


def _strain_mean(rows, key="ratio_to_predicted"):
    v = np.array([r[key] for r in rows])
    return float(v.mean()), float(v.std() / np.sqrt(len(v))) if len(v) > 1 else None


def strain_law(data: dict, products: dict) -> list[dict]:
    """<dl^2> measured over predicted, pooled over the runs with Gamma >= 0.01 (the shared
    quantity is the late E_K/E_P: measured/predicted = 2 (E0'/E0) / (1 + E_K/E_P)), over
    every Gamma, the harmonic regime, the stress-free networks, and from the raw E_P."""
    rows = data["strain_law"]
    g0 = STRAIN_LAW_MIN_GAMMA
    top = [r for r in rows if r["gamma"] >= g0]
    out = []
    if top:
        m, u = _strain_mean(top)
        out.append(row("strain_ratio", "pooled", m, u, f"mean measured/predicted over "
                       f"{len(top)} runs with Gamma >= {g0:g}, <dl^2> = 2 <E_P - E_min>/(k0 "
                       "E): the shared quantity is the late E_K/E_P, measured/predicted = 2 "
                       "(E0'/E0) / (1 + E_K/E_P), so its band is the E_K/E_P claims' halved",
                       n=len(top), setup="paper"))
    for stat, label, sel in (
            ("every_gamma", "every Gamma", rows),
            ("harmonic", f"Gamma < {g0:g} (harmonic regime)",
             [r for r in rows if r["gamma"] < g0]),
            ("stress_free", f"stress-free networks, Gamma >= {g0:g}",
             [r for r in top if r.get("stress_free")])):
        if sel:
            m, u = _strain_mean(sel)
            out.append(row("strain_ratio", stat, m, u, f"{label}: mean measured/predicted "
                           f"over {len(sel)} runs", n=len(sel)))
    raw = [r for r in top if "mean_sq_strain_raw" in r]
    if raw:
        v = np.array([r["mean_sq_strain_raw"] / r["predicted"] for r in raw])
        out.append(row("strain_ratio", "raw", float(v.mean()), float(v.std() / np.sqrt(len(v))),
                       f"raw: <dl^2> from E_P with the stored prestress energy, Gamma >= "
                       f"{g0:g}", n=len(v)))
    return out


def readings(data: dict, products: dict) -> list[dict]:
    """The energy_ratio product's table of readings (:mod:`springflow.products.tables`)."""
    return collect(data, products, (late_ratio, farthest, strain_law))
