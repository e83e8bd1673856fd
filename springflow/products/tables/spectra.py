"""The spectra product's readings: the period of omega_M and its dependence on Gamma and
regularity, the T_i rhythm, omega_M against the two-body frequency and omega_g, and the
breathing mode (:mod:`.breathing`)."""

from __future__ import annotations

import numpy as np

from ... import networks
from . import breathing, collect, row
from .spectra_support import (
    BOOTSTRAP,
    SEED,
    boot_ratio,
    crumpled,
    crumpled_flags,
    period_error,
    resolution,
)

PERIOD_M, PERIOD_M_RANGE = 1.4, 0.1
"""The paper's period of omega_M, "in the range of 1.4 +- 0.1" (tau0): the range reading
counts the spectra inside it and names the farthest."""
SMALL_GAMMA = 0.01
"""The small-Gamma readings pool Gamma <= this."""
GAMMA_LOW, GAMMA_HIGH = 1e-6, 0.2
"""The ends of the paper's Gamma range for "insensitive to Gamma"."""
WEIGHT_EDGE = "0.99"
"""The spectral-weight fraction of the cut-free top of a spectrum the readings use."""


def _g(x: float) -> str:
    """A Gamma in a reading's text: 0.2, 1e-6."""
    return f"{x:g}".replace("e-0", "e-")


RANGE = f"Gamma in [{_g(GAMMA_LOW)}, {_g(GAMMA_HIGH)}]"


def _in_range(r) -> bool:
    return GAMMA_LOW <= r["gamma"] <= GAMMA_HIGH


def _network_medians(data, products, pred, value) -> dict:
    """{network: median of ``value(row)`` over its uncrumpled spectra passing ``pred``}
    (the spectra the crumpling product flags as crumpled left out)."""
    per = {}
    for r in data["table"]:
        if pred(r) and not crumpled(products, r["name"], r["gamma"]):
            per.setdefault(r["name"], []).append(value(r))
    return {n: float(np.median(v)) for n, v in per.items()}


def _edge_periods(data, products, pred, key=WEIGHT_EDGE) -> dict:
    """{network: median over its uncrumpled spectra passing ``pred`` of 2 pi over the
    frequency under which ``key`` of the spectral weight lies}."""
    return _network_medians(data, products, lambda r: "omega_weight_edge" in r and pred(r),
                            lambda r: 2 * np.pi / r["omega_weight_edge"][key])


def _cut_periods(data, pred, cut):
    return np.array([r["period_M_by_cut"][cut] for r in data["table"]
                     if pred(r) and cut in r.get("period_M_by_cut", {})])


def _cuts(data):
    t = data["table"]
    return list(t[0].get("period_M_by_cut", {})) if t else []


def _t_i_period(data, pred):
    """(case, 2 pi / omega_M) from the T_i statistics of the main spectra runs."""
    return [(c, 2 * np.pi / c["omega_M_from_T_i"]["median"]) for c in data["cases"]
            if pred(c["gamma"]) and (c.get("omega_M_from_T_i") or {}).get("median")]


def period(data: dict, products: dict) -> list[dict]:
    """The period of omega_M: the median over networks of each network's median over its
    uncrumpled spectra in the paper's Gamma range (the primary; bootstrap over networks),
    the range over every spectrum and its farthest, the small-Gamma subset, the cut-free
    spectral-weight edges, the amplitude cuts and the T_i statistics."""
    out = []
    med = _network_medians(data, products, _in_range, lambda r: r["period_M"])
    if med:
        v = np.array(list(med.values()))
        rng = np.random.default_rng(SEED)
        boot = np.median(v[rng.integers(0, len(v), (BOOTSTRAP, len(v)))], axis=1) \
            if len(v) > 1 else None
        out.append(row("period_M", "median_networks", float(np.median(v)),
                       None if boot is None else float(boot.std(ddof=1)),
                       f"median over {len(v)} networks of each network's median period over "
                       f"its uncrumpled spectra with {RANGE} (spread over networks "
                       f"{v.min():.3g} to {v.max():.3g}; uncertainty: bootstrap over the "
                       "networks)", n=len(v), setup="paper"))
    return out + _range(data, products) + _small_gamma(data) + _edges(
        data, products, _in_range, RANGE) + _cut_readings(data) + _t_i_readings(data)


def _farthest(t: list[dict]) -> tuple[dict, np.ndarray]:
    v = np.array([r["period_M"] for r in t])
    return t[int(np.argmax(np.abs(v - PERIOD_M)))], v


def _range(data: dict, products: dict) -> list[dict]:
    """The paper's statement as it reads: every period over the networks and the Gamma
    range lies in 1.4 +- 0.1; the period farthest from 1.4 (inside if and only if all are),
    on every spectrum and on the uncrumpled ones."""
    t = [r for r in data["table"] if _in_range(r)]
    if not t:
        return []
    far, v = _farthest(t)
    inside = int(np.sum(np.abs(v - PERIOD_M) <= PERIOD_M_RANGE))
    out = [row("period_M", "farthest", float(far["period_M"]), period_error(far),
               f"every spectrum (the paper's 'in the range', all inside): range "
               f"[{v.min():.3g}, {v.max():.3g}] over {len({r['name'] for r in t})} networks x "
               f"{len({r['gamma'] for r in t})} {RANGE}, {inside} of {len(v)} inside 1.4 +- "
               f"0.1; farthest: {far['name']} at Gamma = {far['gamma']:g} (uncertainty: its "
               f"spectral resolution P^2/T); {crumpled_flags(products, t)}", n=len(v))]
    t = [r for r in t if not crumpled(products, r["name"], r["gamma"])]
    if t:
        far, v = _farthest(t)
        out.append(row("period_M", "farthest_uncrumpled", float(far["period_M"]),
                       period_error(far), f"uncrumpled runs only: range [{v.min():.3g}, "
                       f"{v.max():.3g}] over {len(v)} spectra, farthest {far['name']} at "
                       f"Gamma = {far['gamma']:g}", n=len(v)))
    return out


def _small_gamma(data: dict) -> list[dict]:
    v = np.array([r["period_M"] for r in data["table"] if r["gamma"] <= SMALL_GAMMA])
    if not len(v):
        return []
    return [row("period_M", "small_gamma", float(np.median(v)), float(v.std()),
                f"small Gamma only: median (std) over {len(v)} networks x Gamma <= "
                f"{SMALL_GAMMA:g}", n=len(v))]


def _edges(data, products, pred, what: str) -> list[dict]:
    """The period of the spectrum's cut-free top (each weight fraction) and of its
    small-Gamma bound 2 omega_max, medians over networks."""
    out = []
    keys = sorted({k for r in data["table"] for k in r.get("omega_weight_edge", {})})
    for key in keys:
        med = _edge_periods(data, products, pred, key)
        if med:
            v = np.array(list(med.values()))
            out.append(row("period_M", f"edge:{key}", float(np.median(v)),
                           float(v.std(ddof=1)) if len(v) > 1 else None,
                           f"no amplitude cut: 2 pi over the frequency under which {key} of "
                           f"the spectral weight lies, median over {len(v)} networks ({what}; "
                           f"spread {v.min():.3g} to {v.max():.3g})", n=len(v)))
    bound = [np.pi / r["omega_max_hessian"] for r in data["table"]
             if pred(r) and r.get("omega_max_hessian")]
    if bound:
        out.append(row("period_M", "hessian_bound", float(np.median(bound)), None,
                       "the small-Gamma bound: pi / omega_max of the Hessian (the top line at "
                       f"2 omega_max), median over {len(bound)} spectra ({what})",
                       n=len(bound)))
    return out


def _cut_readings(data: dict) -> list[dict]:
    out = []
    for cut in _cuts(data):
        v = _cut_periods(data, lambda r: r["gamma"] <= SMALL_GAMMA, cut)
        if len(v):
            out.append(row("period_M", f"cut:{cut}", float(np.median(v)), float(v.std()),
                           f"amplitude cut {cut}: median period over {len(v)} networks x "
                           f"Gamma <= {SMALL_GAMMA:g}", n=len(v)))
    return out


def _t_i_readings(data: dict) -> list[dict]:
    out = []
    for c, per in _t_i_period(data, lambda g: g <= SMALL_GAMMA):
        fine = "" if c["omega_M_from_T_i"].get("fine_enough") else " (sampled coarser than 0.01)"
        out.append(row("period_M", f"T_i:{c['name']}:{c['gamma']:g}", per, None,
                       f"T_i statistics: median separation of E_K maxima, {c['name']}, "
                       f"Gamma = {c['gamma']:g}{fine}", network=c["name"], gamma=c["gamma"]))
    return out


def gamma_ratio(data: dict, products: dict) -> list[dict]:
    """The median period at the top of the paper's Gamma range over the bottom (bootstrap
    over networks), under each amplitude cut, the weight edge and the T_i statistics."""
    t = data["table"]
    hi = {r["name"]: r["period_M"] for r in t if r["gamma"] >= GAMMA_HIGH}
    lo = {r["name"]: r["period_M"] for r in t if r["gamma"] <= GAMMA_LOW}
    ends = f"at Gamma = {_g(GAMMA_HIGH)} over Gamma = {_g(GAMMA_LOW)}"
    out = []
    if hi and lo:
        top = [r for r in t if r["gamma"] >= GAMMA_HIGH]
        out.append(row("period_gamma_ratio", "median_networks",
                       float(np.median(list(hi.values())) / np.median(list(lo.values()))),
                       boot_ratio(hi, lo), f"median period {ends} ({len(hi)} networks; "
                       f"uncertainty: bootstrap over networks); at Gamma = {_g(GAMMA_HIGH)}: "
                       f"{crumpled_flags(products, top)}", n=len(hi), setup="paper"))
    for cut in _cuts(data):
        h = _cut_periods(data, lambda r: r["gamma"] >= GAMMA_HIGH, cut)
        low = _cut_periods(data, lambda r: r["gamma"] <= GAMMA_LOW, cut)
        if len(h) and len(low):
            out.append(row("period_gamma_ratio", f"cut:{cut}",
                           float(np.median(h) / np.median(low)), None,
                           f"amplitude cut {cut}: median period {ends}"))
    h = _edge_periods(data, products, lambda r: r["gamma"] >= GAMMA_HIGH)
    low = _edge_periods(data, products, lambda r: r["gamma"] <= GAMMA_LOW)
    if h and low:
        out.append(row("period_gamma_ratio", f"edge:{WEIGHT_EDGE}",
                       float(np.median(list(h.values())) / np.median(list(low.values()))),
                       boot_ratio(h, low), f"no amplitude cut: the {WEIGHT_EDGE} "
                       f"spectral-weight edge's period {ends}, medians over the networks, "
                       "uncrumpled spectra only"))
    ti = _t_i_period(data, lambda g: True)
    h = [per for c, per in ti if c["gamma"] >= GAMMA_HIGH]
    low = [per for c, per in ti if c["gamma"] <= GAMMA_LOW]
    if h and low:
        out.append(row("period_gamma_ratio", "T_i", float(np.median(h) / np.median(low)),
                       None, f"T_i statistics of the main runs: period {ends}"))
    return out


def t_i_ratio(data: dict, products: dict) -> list[dict]:
    """The T_i rhythm (2 pi over the median separation of E_K maxima) at the top of the
    paper's Gamma range over the bottom, on the main spectra runs."""
    ti = _t_i_period(data, lambda g: True)
    hi = {c["name"]: per for c, per in ti if c["gamma"] >= GAMMA_HIGH}
    lo = {c["name"]: per for c, per in ti if c["gamma"] <= GAMMA_LOW}
    if not (hi and lo):
        return []
    # one run per network at each end: the uncertainty is the median's sampling error over
    # the run's own T_i (1.2533 sigma / sqrt(N) of a median, sigma from the 5th percentile)
    errs = []
    for c, per in ti:
        s = c["omega_M_from_T_i"]
        if s.get("p05") and s.get("count"):
            sigma = abs(2 * np.pi / s["p05"] - per) / 1.645
            errs.append((1.2533 * sigma / np.sqrt(s["count"])) / per)
    u = float(np.sqrt(2) * np.median(errs)) if errs else None
    return [row("T_i_ratio", "median_networks",
                float(np.median(list(hi.values())) / np.median(list(lo.values()))),
                boot_ratio(hi, lo) or u, f"median T_i period at Gamma = {_g(GAMMA_HIGH)} "
                f"over Gamma = {_g(GAMMA_LOW)} ({len(hi)} and {len(lo)} runs; uncertainty: "
                "bootstrap over networks, or with one network the median's sampling error on "
                "both ends)", n=len(hi), setup="paper")]


def omega_M(data: dict, products: dict) -> list[dict]:
    """The smallest omega_M over every network and Gamma, and over each network's omega_g
    (its breathing run nearest the primary amplitude)."""
    t = data["table"]
    if not t:
        return []
    r = min(t, key=lambda x: x["omega_M"])
    m, um = float(r["omega_M"]), resolution(r)
    how = (f"smallest omega_M of {len(t)} spectra: {r['name']} at Gamma = {r['gamma']:g} "
           "(uncertainty: the spectral resolution 2 pi / T)")
    out = [row("omega_M", "min", m, um, how, n=len(t), setup="paper")]
    rows = (data.get("breathing") or [])
    for name in dict.fromkeys(b["name"] for b in rows if b["network"].get("kind") != "flatfaced"):
        b = breathing.primary([x for x in rows if x["name"] == name])
        g, ug = b["omega_g"], b.get("omega_resolution")
        if g:
            out.append(row("omega_M_over_omega_g", "min", m / g,
                           float(m / g * np.hypot(um / m, (ug or 0.0) / g)),
                           f"{how}, over omega_g = {g:.3g} ({name}: highest peak of the R_g(t) "
                           f"spectrum, radial start of {b['amplitude']:g} l0)", network=name,
                           setup="paper"))
    return out


def regularity(data: dict, products: dict) -> list[dict]:
    """The median period of the amorphous spectra over the regular ones, Gamma <= 0.01
    (bootstrap over the spectra of each family)."""
    t = [r for r in data["table"] if r["gamma"] <= SMALL_GAMMA]
    am = {(r["name"], r["gamma"]): r["period_M"] for r in t
          if networks.family(r["network"]) == "amorphous"}
    rg = {(r["name"], r["gamma"]): r["period_M"] for r in t
          if networks.family(r["network"]) == "regular"}
    if not (am and rg):
        return []
    return [row("period_regularity_ratio", "median_spectra",
                float(np.median(list(am.values())) / np.median(list(rg.values()))),
                boot_ratio(am, rg, paired=False), f"amorphous over regular, Gamma <= "
                f"{SMALL_GAMMA:g} (uncertainty: bootstrap over the spectra of each family)",
                n=len(am) + len(rg), setup="paper")]


def readings(data: dict, products: dict) -> list[dict]:
    """The spectra product's table of readings (:mod:`springflow.products.tables`)."""
    return collect(data, products, (period, gamma_ratio, t_i_ratio, omega_M, regularity,
                                    breathing.omega_g))
