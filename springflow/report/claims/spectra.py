"""Claims of the paper's Sec. III B: the bound omega_M of the kinetic-energy spectrum and
the breathing-mode frequency omega_g."""

from __future__ import annotations

import numpy as np

from ... import networks
from ..bands import band
from ..base import Claim, Reading, get, paper
from .breathing import omega_g_primary, omega_g_readings
from .spectra_support import (
    BOOTSTRAP,
    SEED,
    boot_ratio,
    crumpled,
    crumpled_flags,
    period_error,
    resolution,
)

SMALL_GAMMA = 0.01
"""The primary period_M reading pools Gamma <= this."""
GAMMA_LOW, GAMMA_HIGH = 1e-6, 0.2
"""The ends of the paper's Gamma range for "insensitive to Gamma"."""

PRODUCT = "spectra"
"""The product the claims of this section read."""
def _g(x: float) -> str:
    """A Gamma in a reading's text: 0.2, 1e-6."""
    return f"{x:g}".replace("e-0", "e-")


def _period(p, pred):
    t = [r for r in get(p, PRODUCT)["table"] if pred(r)]
    return np.array([r["period_M"] for r in t])


def _period_small_gamma(p, c):
    v = _period(p, lambda r: r["gamma"] <= SMALL_GAMMA)
    how = f"median (std) over {len(v)} networks x Gamma <= {SMALL_GAMMA:g}"
    return float(np.median(v)), float(v.std()), how


def _in_range(p):
    return [r for r in get(p, PRODUCT)["table"] if GAMMA_LOW <= r["gamma"] <= GAMMA_HIGH]


def _period_range(p, c):
    """The paper's statement as it reads: every period of omega_M over the (7,q) and
    amorphous networks and Gamma in [1e-6, 0.2] lies in 1.4 +- 0.1. The measurement is the
    period farthest from 1.4 (it agrees if and only if all lie inside), the range beside."""
    t = _in_range(p)
    if not t:
        return None, None, "no spectra in the paper's Gamma range"
    v = np.array([r["period_M"] for r in t])
    far = t[int(np.argmax(np.abs(v - c.paper_value)))]
    inside = int(np.sum(np.abs(v - c.paper_value) <= c.tolerance.value))
    return float(far["period_M"]), period_error(far), (
        f"range [{v.min():.3g}, {v.max():.3g}] over {len({r['name'] for r in t})} networks x "
        f"{len({r['gamma'] for r in t})} Gamma in [{_g(GAMMA_LOW)}, {_g(GAMMA_HIGH)}], "
        f"{inside} of {len(v)} inside 1.4 +- 0.1; farthest: {far['name']} at Gamma = "
        f"{far['gamma']:g} (uncertainty: its spectral resolution P^2/T); {crumpled_flags(p, t)}")


def _network_medians(p, pred, value) -> dict:
    """{network: median of ``value(row)`` over its uncrumpled spectra passing ``pred``}
    (the spectra the crumpling product flags as crumpled left out)."""
    per = {}
    for r in get(p, PRODUCT)["table"]:
        if pred(r) and not crumpled(p, r["name"], r["gamma"]):
            per.setdefault(r["name"], []).append(value(r))
    return {n: float(np.median(v)) for n, v in per.items()}


def _period_median(p, c):
    """The primary: the period of omega_M as a median over the networks (each network's
    median over its uncrumpled spectra with Gamma in the paper's range), its uncertainty a
    bootstrap over the networks."""
    med = _network_medians(p, lambda r: GAMMA_LOW <= r["gamma"] <= GAMMA_HIGH,
                           lambda r: r["period_M"])
    if not med:
        return None, None, "no uncrumpled spectra in the paper's Gamma range"
    v = np.array(list(med.values()))
    rng = np.random.default_rng(SEED)
    boot = np.median(v[rng.integers(0, len(v), (BOOTSTRAP, len(v)))], axis=1) \
        if len(v) > 1 else None
    return float(np.median(v)), None if boot is None else float(boot.std(ddof=1)), (
        f"median over {len(v)} networks of each network's median period over its "
        f"uncrumpled spectra with Gamma in [{_g(GAMMA_LOW)}, {_g(GAMMA_HIGH)}] (spread "
        f"over networks {v.min():.3g} to {v.max():.3g}; uncertainty: bootstrap over the "
        "networks)")


WEIGHT_EDGE = "0.99"
"""The spectral-weight fraction of the cut-free top of a spectrum the readings use."""


def _edge_periods(p, pred, key=WEIGHT_EDGE) -> dict:
    """{network: median over its uncrumpled spectra passing ``pred`` of 2 pi over the
    frequency under which ``key`` of the spectral weight lies}."""
    return _network_medians(p, lambda r: "omega_weight_edge" in r and pred(r),
                            lambda r: 2 * np.pi / r["omega_weight_edge"][key])


def _edge_readings(p, c, pred, what: str) -> list:
    """The period of the spectrum's cut-free top (each weight fraction) and of its
    small-Gamma bound 2 omega_max, medians over networks."""
    out = []
    keys = sorted({k for r in get(p, PRODUCT)["table"] for k in r.get("omega_weight_edge",
                                                                       {})})
    for key in keys:
        med = _edge_periods(p, pred, key)
        if med:
            v = np.array(list(med.values()))
            out.append(Reading(f"no amplitude cut: 2 pi over the frequency under which {key} "
                               f"of the spectral weight lies, median over {len(v)} networks "
                               f"({what}; spread {v.min():.3g} to {v.max():.3g})",
                               float(np.median(v)), float(v.std(ddof=1)) if len(v) > 1 else
                               None, c.paper_value, c.tolerance, c.unit))
    bound = [np.pi / r["omega_max_hessian"] for r in get(p, PRODUCT)["table"]
             if pred(r) and r.get("omega_max_hessian")]
    if bound:
        out.append(Reading(f"the small-Gamma bound: pi / omega_max of the Hessian (the top line "
                           f"at 2 omega_max), median over {len(bound)} spectra ({what})",
                           float(np.median(bound)), None, c.paper_value, c.tolerance, c.unit))
    return out


def _period_range_uncrumpled(p, c):
    """The range reading on the spectra the crumpling product does not flag as crumpled."""
    t = [r for r in _in_range(p) if not crumpled(p, r["name"], r["gamma"])]
    if not t:
        return None
    v = np.array([r["period_M"] for r in t])
    far = t[int(np.argmax(np.abs(v - c.paper_value)))]
    return Reading(f"uncrumpled runs only: range [{v.min():.3g}, {v.max():.3g}] over "
                   f"{len(v)} spectra, farthest {far['name']} at Gamma = {far['gamma']:g}",
                   float(far["period_M"]), period_error(far), c.paper_value, c.tolerance,
                   c.unit)


def _by_name(p, pred) -> dict:
    return {r["name"]: r["period_M"] for r in get(p, PRODUCT)["table"] if pred(r)}


def _period_gamma_ratio(p, c):
    hi = _by_name(p, lambda r: r["gamma"] >= GAMMA_HIGH)
    lo = _by_name(p, lambda r: r["gamma"] <= GAMMA_LOW)
    if not (hi and lo):
        return None, None, "needs spectra at both ends of the Gamma range"
    rows = [r for r in get(p, PRODUCT)["table"] if r["gamma"] >= GAMMA_HIGH]
    how = (f"median period at Gamma = {_g(GAMMA_HIGH)} over Gamma = {_g(GAMMA_LOW)} "
           f"({len(hi)} networks; uncertainty: bootstrap over networks); at "
           f"Gamma = {_g(GAMMA_HIGH)}: {crumpled_flags(p, rows)}")
    return (float(np.median(list(hi.values())) / np.median(list(lo.values()))),
            boot_ratio(hi, lo), how)


def _cut_periods(p, pred, cut):
    t = [r for r in get(p, PRODUCT)["table"] if pred(r) and "period_M_by_cut" in r]
    return np.array([r["period_M_by_cut"][cut] for r in t if cut in r["period_M_by_cut"]])


def _cuts(p):
    t = get(p, PRODUCT)["table"]
    return list(t[0].get("period_M_by_cut", {})) if t else []


def _t_i_period(p, gamma_pred):
    """2 pi / omega_M from the T_i statistics of the main spectra runs."""
    out = []
    for c in get(p, PRODUCT)["cases"]:
        ti = c.get("omega_M_from_T_i") or {}
        if gamma_pred(c["gamma"]) and ti.get("median"):
            out.append((c, 2 * np.pi / ti["median"]))
    return out


def _period_readings(p, claim):
    m, u, how = _period_small_gamma(p, claim)
    r, ru, rhow = _period_range(p, claim)
    out = [Reading(f"every spectrum (the paper's 'in the range', all inside): {rhow}", r,
                   ru, claim.paper_value, claim.tolerance, claim.unit),
           Reading(f"small Gamma only: {how}", m, u, claim.paper_value, claim.tolerance,
                   claim.unit)]
    if (un := _period_range_uncrumpled(p, claim)) is not None:
        out.append(un)
    out += _edge_readings(p, claim, lambda r: GAMMA_LOW <= r["gamma"] <= GAMMA_HIGH,
                          f"Gamma in [{_g(GAMMA_LOW)}, {_g(GAMMA_HIGH)}]")
    for cut in _cuts(p):
        v = _cut_periods(p, lambda r: r["gamma"] <= SMALL_GAMMA, cut)
        if len(v):
            out.append(Reading(f"amplitude cut {cut}: median period over {len(v)} networks x "
                               f"Gamma <= {SMALL_GAMMA:g}", float(np.median(v)),
                               float(v.std()), claim.paper_value, claim.tolerance, claim.unit))
    for c, per in _t_i_period(p, lambda g: g <= SMALL_GAMMA):
        fine = "" if c["omega_M_from_T_i"].get("fine_enough") else " (sampled coarser than 0.01)"
        out.append(Reading(f"T_i statistics: median separation of E_K maxima, {c['name']}, "
                           f"Gamma = {c['gamma']:g}{fine}", per, None, claim.paper_value,
                           claim.tolerance, claim.unit))
    return out


def _gamma_ratio_readings(p, claim):
    out = []
    for cut in _cuts(p):
        hi = _cut_periods(p, lambda r: r["gamma"] >= GAMMA_HIGH, cut)
        lo = _cut_periods(p, lambda r: r["gamma"] <= GAMMA_LOW, cut)
        if len(hi) and len(lo):
            out.append(Reading(f"amplitude cut {cut}: median period at Gamma = {_g(GAMMA_HIGH)} "
                               f"over Gamma = {_g(GAMMA_LOW)}",
                               float(np.median(hi) / np.median(lo)), None, claim.paper_value,
                               claim.tolerance, claim.unit))
    hi = _edge_periods(p, lambda r: r["gamma"] >= GAMMA_HIGH)
    lo = _edge_periods(p, lambda r: r["gamma"] <= GAMMA_LOW)
    if hi and lo:
        out.append(Reading(f"no amplitude cut: the {WEIGHT_EDGE} spectral-weight edge's period "
                           f"at Gamma = {_g(GAMMA_HIGH)} over Gamma = {_g(GAMMA_LOW)}, "
                           "medians over the networks, uncrumpled spectra only",
                           float(np.median(list(hi.values())) / np.median(list(lo.values()))),
                           boot_ratio(hi, lo), claim.paper_value, claim.tolerance, claim.unit))
    ti = _t_i_period(p, lambda g: True)
    hi = [per for c, per in ti if c["gamma"] >= GAMMA_HIGH]
    lo = [per for c, per in ti if c["gamma"] <= GAMMA_LOW]
    if hi and lo:
        out.append(Reading(f"T_i statistics of the main runs: period at Gamma = {_g(GAMMA_HIGH)} "
                           f"over Gamma = {_g(GAMMA_LOW)}", float(np.median(hi) / np.median(lo)),
                           None, claim.paper_value, claim.tolerance, claim.unit))
    return out


def _t_i_ratio(p, c):
    """The T_i rhythm (2 pi over the median separation of E_K maxima) at the top of the
    paper's Gamma range over the bottom, on the main spectra runs."""
    ti = _t_i_period(p, lambda g: True)
    hi = {cc["name"]: per for cc, per in ti if cc["gamma"] >= GAMMA_HIGH}
    lo = {cc["name"]: per for cc, per in ti if cc["gamma"] <= GAMMA_LOW}
    if not (hi and lo):
        return None, None, "needs main spectra runs at both ends of the Gamma range"
    # one run per network at each end: the uncertainty is the median's sampling error over
    # the run's own T_i (1.2533 sigma / sqrt(N) of a median, sigma from the 5th percentile)
    errs = []
    for cc, per in ti:
        s = cc["omega_M_from_T_i"]
        if s.get("p05") and s.get("count"):
            sigma = abs(2 * np.pi / s["p05"] - per) / 1.645
            errs.append((1.2533 * sigma / np.sqrt(s["count"])) / per)
    u = float(np.sqrt(2) * np.median(errs)) if errs else None
    return (float(np.median(list(hi.values())) / np.median(list(lo.values()))),
            boot_ratio(hi, lo) or u, (
                f"median T_i period at Gamma = {_g(GAMMA_HIGH)} over Gamma = {_g(GAMMA_LOW)} "
                f"({len(hi)} and {len(lo)} runs; uncertainty: bootstrap over networks, or "
                "with one network the median's sampling error on both ends)"))


def _omega_M_min(p, c):
    """The smallest omega_M over every network and Gamma of the table."""
    t = get(p, PRODUCT)["table"]
    if not t:
        return None, None, "no spectra"
    r = min(t, key=lambda x: x["omega_M"])
    return float(r["omega_M"]), resolution(r), (
        f"smallest omega_M of {len(t)} spectra: {r['name']} at Gamma = {r['gamma']:g} "
        "(uncertainty: the spectral resolution 2 pi / T)")


def _omega_M_over_omega_g(p, c):
    m, um, how = _omega_M_min(p, c)
    g, ug, ghow = omega_g_primary(p, c)
    if m is None or not g:
        return None, None, "needs spectra and a breathing run"
    u = m / g * np.hypot(um / m, (ug or 0.0) / g)
    return m / g, float(u), f"{how}, over omega_g = {g:.3g} ({ghow})"


def _period_regularity_ratio(p, c):
    t = [r for r in get(p, PRODUCT)["table"] if r["gamma"] <= SMALL_GAMMA]
    am = {(r["name"], r["gamma"]): r["period_M"] for r in t
          if networks.family(r["network"]) == "amorphous"}
    rg = {(r["name"], r["gamma"]): r["period_M"] for r in t
          if networks.family(r["network"]) == "regular"}
    if not (am and rg):
        return None, None, "needs regular and amorphous spectra"
    return (float(np.median(list(am.values())) / np.median(list(rg.values()))),
            boot_ratio(am, rg, paired=False),
            f"amorphous over regular, Gamma <= {SMALL_GAMMA:g} (uncertainty: bootstrap over "
            "the spectra of each family)")


CLAIMS = [
    Claim("T_i_rhythm_gamma", "III B", "the T_i rhythm is almost invariant over Gamma",
          1.0, "1 (ratio)", band("almost invariant"), PRODUCT, _t_i_ratio,
          words="almost invariant",
          quote=("it is almost invariant as the strength of the disturbance is varied by "
                 "several orders of magnitude."),
          statistic="the dominant rhythm of the T_i series, Gamma over several decades"),
    Claim("omega_M_above_two_body", "III B", "omega_M is larger than the two-body E_K "
          "frequency 2 sqrt(2) = 2.8", 2 * np.sqrt(2), "1/tau0", band("larger than"),
          PRODUCT, _omega_M_min,
          words="larger than",
          quote=("Note that $\\omega_M$ is also larger than the eigenfrequency of the "
                 "free-standing system of two identical masses $m$ connected by a spring of "
                 "stiffness $k_0$."),
          statistic="omega_M of every network and Gamma against 2 sqrt(2 k0/m)",
          kind="bound",
          theorem=("for any network omega_max^2 >= 2 k0/m (the Rayleigh quotient of one "
                   "bond's stretch), and the E_K spectrum's top line sits at 2 omega_max, so "
                   "omega_M >= 2 sqrt(2) > sqrt(2): it holds for every network")),
    Claim("omega_M_above_omega_g", "III B", "omega_M is much larger than omega_g", 1.0,
          "1 (ratio)", band("much larger"), PRODUCT, _omega_M_over_omega_g,
          words="much larger",
          quote=("For comparison, $\\omega_M$ is much larger than the frequency of the global "
                 "breathing mode ($\\omega_g$)."),
          statistic="the smallest omega_M over the breathing-mode frequency (ratio above 1)",
          network={"kind": "regular", "p": 7, "q": 0},
          depends_on=("omega_g",), kind="bound",
          theorem=("omega_max^2 >= omega_g^2 (the Rayleigh quotient of the breathing mode "
                   "is at most the largest eigenvalue), and omega_M ~ 2 omega_max, so "
                   "omega_M / omega_g >= 2 for any network")),
    Claim("period_M", "III B", "the period of omega_M is 1.4 +- 0.1 for (7,q) and amorphous "
          "networks", 1.4, "tau0", band("in the range of", value=0.1), PRODUCT,
          _period_median, readings=_period_readings,
          previous="every spectrum (the paper's 'in the range'",
          words="in the range of",
          quote=("The period corresponding to the maximum frequency $\\omega_M$ is in the "
                 "range of $1.4\\pm 0.1$."),
          statistic="the range over (7,q) and amorphous networks of identical V, Gamma in "
                    "[1e-6, 0.2]"),
    Claim("omega_M_gamma", "III B", "omega_M is insensitive to Gamma (1e-6 to 0.2)", 1.0,
          "1 (ratio)", band("insensitive"), PRODUCT, _period_gamma_ratio,
          readings=_gamma_ratio_readings,
          words="insensitive",
          quote=("The value of the maximum frequency is insensitive to the disturbance "
                 "strength $\\Gamma$."),
          statistic="the spectral bound over Gamma = 1e-6 to 0.2"),
    Claim("omega_M_regularity", "III B", "omega_M is independent of regularity", 1.0,
          "1 (ratio)", band("independent"), PRODUCT, _period_regularity_ratio,
          words="independent",
          quote=("Here, we emphasize that this dominant frequency is independent of the "
                 "regularity of the spring network"),
          statistic="regular against amorphous networks of identical V"),
    Claim("omega_g", "III B", "breathing-mode frequency omega_g = 0.86 for (7,0)",
          paper(PRODUCT, "omega_g_7_0"),
          "1/tau0", band("= (two figures)"), PRODUCT, omega_g_primary,
          readings=omega_g_readings,
          network={"kind": "regular", "p": 7, "q": 0},
          words="= (two figures)",
          quote=("The resulting eigenfrequency is $\\omega_g=0.86$ for the case of $(7, "
                 "0)$ configuration."),
          statistic="one run of (7,0) from a uniform radial displacement"),
]
