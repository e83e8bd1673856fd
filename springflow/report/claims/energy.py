"""Claims of the paper's Sec. III C on energies: E_K/E_P at late times and the bond-strain
law."""

from __future__ import annotations

import numpy as np

from ... import networks
from ..bands import band
from ..base import Claim, Reading, Tolerance, get, same_gamma

RATIO_TOL = band("approaches unity")
REGULAR_7_3 = {"kind": "regular", "p": 7, "q": 3}
AMORPHOUS_1000 = {"kind": "amorphous", "n": 1000, "seed": 1}
STRAIN_LAW_MIN_GAMMA = 0.01
"""The primary strain-law reading pools the runs with Gamma >= this (below, harmonic)."""

PRODUCT = "energy_ratio"
"""The product the claims of this section read."""
EXCESS = ("the excess over 1 is, exactly, the virial identity's mean-extension term A plus "
          "its boundary term B (energy_ratio.json virial_identity, measured term by term "
          "from each run's files; the primary's 'how' gives them): a phantom network's "
          "springs stretch on average under the disturbance, and a window shorter than the "
          "slowest mode leaves B; the soft-mode crossover model is a rejected alternative "
          "(its chi^2 among the readings)")


def _paper_ratio(spec: dict) -> float:
    """The paper's late E_K/E_P, V/(V - 2), for the network of ``spec``."""
    V = networks.size(spec)
    return V / (V - 2)


def _case(p, name, gamma, protocol="none"):
    for c in get(p, PRODUCT)["cases"]:
        if c["name"] == name and same_gamma(c["gamma"], gamma) and \
                c.get("remove_momentum", "none") == protocol:
            return c
    return None


def _ratio(p, claim):
    name, gamma = claim.network_name, claim.params["gamma"]
    c = _case(p, name, gamma)
    if c is None:
        return None, None, ""
    state = "stress-free" if c["stress_free"] else (
        f"STRAINED (max strain {100 * c['max_strain']:.2g}%; no stress-free network of this "
        "V exists in the run)")
    with_b = c.get("late_ratio_err_with_boundary")  # the boundary term is a sampling error
    err = c["late_ratio_err"] if with_b is None else with_b
    return c["late_ratio"], err, (
        f"{name}, {state}, Gamma = {gamma:g}, <E_K>/<E_P - E_min> (no momentum removed; "
        + ("uncertainty: block error" if with_b is None else
           "uncertainty: block error and the boundary term B in quadrature") + ")"
        + identity_terms(c))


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


def _ratio_readings(p, claim):
    """The late ratio against each equipartition reading, momentum removed, the raw
    ratio, the harmonic regime, and (amorphous) a stress-free network."""
    name, gamma = claim.network_name, claim.params["gamma"]
    c = _case(p, name, gamma)
    if c is None:
        return []
    u = claim.unit
    v = c.get("virial_identity")
    ident = [] if not v else [
        Reading("the late ratio with its block error alone (the boundary term B left out)",
                c["late_ratio"], c["late_ratio_err"], claim.paper_value, RATIO_TOL, u,
                "paper")]
    for w in get(p, PRODUCT).get("window_cases") or []:
        if w["name"] == name and same_gamma(w["gamma"], gamma) and \
                w.get("remove_momentum", "none") == "none" and w.get("virial_identity"):
            v = w["virial_identity"]
            ident.append(Reading(
                f"the long run ({w['scene']}) over [{v['window'][0]:g}, {v['window'][1]:g}] "
                f"tau0, {v['window_over_slowest_period']:.3g} periods of the slowest mode: "
                f"1 + A + B = 1 + {v['extension']:.4f} + {v['boundary']:.4f} (block error "
                "and B in quadrature)", w["late_ratio"], w["late_ratio_err_with_boundary"],
                claim.paper_value, RATIO_TOL, u, "paper", setup="paper"))
    out = [*ident, Reading("same runs, against the equipartition value for no momentum removal "
                   "(V + 2)/(V - 2)", c["late_ratio"], c["late_ratio_err"],
                   c["predicted_equipartition"], RATIO_TOL, u, "equipartition, protocol"),
           Reading("same runs, against 1 + 2 K_rb/(E0 - K_rb) from each replica's "
                   "measured rigid-body kinetic energy", c["late_ratio"],
                   c["late_ratio_err"], c["predicted_from_rigid_body"], RATIO_TOL, u,
                   "per-replica harmonic prediction"),
           Reading("raw <E_K>/<E_P> (E_P with the energy stored in the relaxed network)",
                   c["late_ratio_raw"], c["late_ratio_err"], c["paper_prediction"],
                   RATIO_TOL, u, "paper")]
    model = get(p, PRODUCT).get("crossover_model") or {}
    if c.get("predicted_collective_crossover") is not None and model.get("fitted"):
        role = "fitted on" if name in model["fit_set"] else "held out from the fit on"
        out.append(Reading(f"rejected alternative, the collective crossover model (chi^2 of "
                           f"its fit {model.get('chi2_fit', float('nan')):.4g}): "
                           f"{c['quartic_modes_collective']} modes "
                           f"with omega^2 < c Gamma quartic, c = {model['c']:.3g} ({role} "
                           f"{', '.join(model['fit_set'])}; held out: {model['held_out_fit']})",
                           c["late_ratio"], c["late_ratio_err"],
                           c["predicted_collective_crossover"], Tolerance("abs", 0.0), u,
                           "collective crossover model"))
    nm = _case(p, name, gamma, "linear+angular")
    if nm is not None:
        out.append(Reading("linear and angular momentum removed, against 1 (harmonic)",
                           nm["late_ratio"], nm["late_ratio_err"],
                           nm["predicted_equipartition"], RATIO_TOL, u,
                           "equipartition, protocol"))
    own = sorted((x for x in get(p, PRODUCT)["cases"] if x["name"] == name
                  and x.get("remove_momentum", "none") == "none"), key=lambda x: x["gamma"])
    if own and own[0]["gamma"] < gamma:
        lo = own[0]
        out.append(Reading(f"harmonic regime: Gamma = {lo['gamma']:g}, against the "
                           "per-replica harmonic prediction", lo["late_ratio"],
                           lo["late_ratio_err"], lo["predicted_from_rigid_body"],
                           RATIO_TOL, u, "per-replica harmonic prediction"))
    if networks.family(c["network"]) == "amorphous" and not c["stress_free"]:
        sf = next((x for x in get(p, PRODUCT)["cases"]
                   if networks.family(x["network"]) == "amorphous" and x["stress_free"]
                   and same_gamma(x["gamma"], gamma)
                   and x.get("remove_momentum", "none") == "none"), None)
        if sf is not None:
            out.append(Reading(f"a stress-free amorphous network ({sf['name']}, V = "
                               f"{sf['V']}), Gamma = {gamma:g}, against V/(V - 2)",
                               sf["late_ratio"], sf["late_ratio_err"],
                               sf["paper_prediction"], RATIO_TOL, u, "paper"))
    return out


def _strain_mean(rows, key="ratio_to_predicted"):
    v = np.array([r[key] for r in rows])
    return float(v.mean()), float(v.std() / np.sqrt(len(v))) if len(v) > 1 else None


STRAIN_TOL = Tolerance("abs", RATIO_TOL.value / 2)
"""The strain law shares the late ratio's measurement: with energy conserved,
<dl^2>/((V/2E) Gamma^2) = 2 (E0'/E0) / (1 + E_K/E_P), whose slope in E_K/E_P is -1/2 near
1, so the E_K/E_P claims' band of 0.01 is 0.005 on the strain ratio (4416eec judged it
with 0.05: a band of 0.10 on the same E_K/E_P)."""


def _strain_law(p, c):
    rows = [r for r in get(p, PRODUCT)["strain_law"]
            if r["gamma"] >= STRAIN_LAW_MIN_GAMMA]
    m, u = _strain_mean(rows)
    return m, u, (f"mean measured/predicted over {len(rows)} runs with Gamma >= "
                  f"{STRAIN_LAW_MIN_GAMMA:g}, <dl^2> = 2 <E_P - E_min>/(k0 E): the shared "
                  "quantity is the late E_K/E_P, measured/predicted = 2 (E0'/E0) / (1 + "
                  "E_K/E_P), so its band is the E_K/E_P claims' halved")


def _strain_readings(p, c):
    rows = get(p, PRODUCT)["strain_law"]
    g0 = STRAIN_LAW_MIN_GAMMA
    tol, unit, out = c.tolerance, c.unit, []
    for label, sel in (("every Gamma", rows),
                       (f"Gamma < {g0:g} (harmonic regime)", [r for r in rows
                                                             if r["gamma"] < g0]),
                       (f"stress-free networks, Gamma >= {g0:g}",
                        [r for r in rows if r["gamma"] >= g0 and r.get("stress_free")])):
        if sel:
            m, u = _strain_mean(sel)
            out.append(Reading(f"{label}: mean measured/predicted over {len(sel)} runs", m, u,
                               c.paper_value, tol, unit))
    raw = [r for r in rows if r["gamma"] >= g0 and "mean_sq_strain_raw" in r]
    if raw:
        v = np.array([r["mean_sq_strain_raw"] / r["predicted"] for r in raw])
        out.append(Reading(f"raw: <dl^2> from E_P with the stored prestress energy, Gamma >= "
                           f"{g0:g}", float(v.mean()), float(v.std() / np.sqrt(len(v))),
                           c.paper_value, tol, unit))
    return out


def _ratio_farthest(p, claim):
    """The late E_K/(E_P - E_min) farthest from 1 over every network and Gamma (no momentum
    removed): the paper's "regardless of" read as a statement about all of them."""
    cases = [c for c in get(p, PRODUCT)["cases"] if c.get("remove_momentum", "none") == "none"]
    if not cases:
        return None, None, "no cases"
    far = max(cases, key=lambda c: abs(c["late_ratio"] - 1.0))
    fams = sorted({networks.family(c["network"]) for c in cases})
    return far["late_ratio"], far["late_ratio_err"], (
        f"farthest from 1 of {len(cases)} late ratios ({', '.join(fams)}, V "
        f"{min(c['V'] for c in cases)} to {max(c['V'] for c in cases)}, Gamma "
        f"{min(c['gamma'] for c in cases):g} to {max(c['gamma'] for c in cases):g}): "
        f"{far['name']} at Gamma = {far['gamma']:g}")


CLAIMS = [
    Claim("ek_ep_regardless", "III C", "E_K/E_P approaches unity for t > 10 regardless of "
          "Gamma, regularity and size", 1.0, "1 (ratio)", RATIO_TOL, PRODUCT,
          _ratio_farthest,
          words="approaches unity",
          quote=("It is found that the ratio $E_K/E_P$ approaches unity in the long run "
                 "(typically $t > 10$), regardless of the disturbance strength, the regularity "
                 "and the size of the spring networks."),
          statistic="E_K/E_P curves of regular and amorphous networks of several sizes and "
                    "Gamma",
          depends_on=("ek_ep_regular", "ek_ep_amorphous")),
    Claim("ek_ep_regular", "III C", "E_K/E_P -> V/(V - 2) at late times, (7,3), Gamma = 0.01",
          _paper_ratio(REGULAR_7_3), "1 (ratio)", RATIO_TOL, PRODUCT, _ratio, note=EXCESS,
          readings=_ratio_readings, network=REGULAR_7_3, params={"gamma": 0.01},
          words="approaches unity",
          quote=("It is found that the ratio $E_K/E_P$ approaches unity in the long run "
                 "(typically $t > 10$), regardless of the disturbance strength, the "
                 "regularity and the size of the spring networks."),
          statistic="E_K/E_P in time of one run each (Fig. 4), against V/(V - 2) (Eq. therm)"),
    Claim("ek_ep_amorphous", "III C", "E_K/E_P -> V/(V - 2), amorphous V = 1000, Gamma = 0.1",
          _paper_ratio(AMORPHOUS_1000), "1 (ratio)", RATIO_TOL, PRODUCT, _ratio, note=EXCESS,
          readings=_ratio_readings, network=AMORPHOUS_1000, params={"gamma": 0.1},
          words="approaches unity",
          quote=("It is found that the ratio $E_K/E_P$ approaches unity in the long run "
                 "(typically $t > 10$), regardless of the disturbance strength, the "
                 "regularity and the size of the spring networks."),
          statistic="E_K/E_P in time of one run each (Fig. 4), against V/(V - 2) (Eq. therm)"),
    Claim("strain_law", "III C", "<dl^2>/l0^2 = (V/2E) Gamma^2 ~ Gamma^2/6", 1.0,
          "1 (ratio)", STRAIN_TOL, PRODUCT, _strain_law,
          "measured/predicted ratio", readings=_strain_readings,
          depends_on=("ek_ep_regular", "ek_ep_amorphous"),
          words="approaches unity",
          quote=("Equation~(\\ref{ell}) establishes the relation between the mean squared "
                 "bond strain and the disturbance strength $\\Gamma$ for the system in "
                 "equilibrium."),
          statistic="<dl^2>/l0^2 = (V/2E) Gamma^2 in equilibrium"),
]
