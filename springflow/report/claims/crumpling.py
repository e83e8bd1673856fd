"""Claims of the paper's Sec. III C on crumpling: the collapse time tau_c of (7,0), the
critical strength Gamma_c of each family and the critical bond strain."""

from __future__ import annotations

import math

import numpy as np

from ...defaults import DEFAULTS
from ..bands import band
from ..base import Claim, Reading, Tolerance, get, paper, same_gamma

REGULAR_7_0 = {"kind": "regular", "p": 7, "q": 0}
TAU_C_TOLERANCE = band("about")
STRAIN_TOLERANCE = band("= (two figures)")

PRODUCT = "crumpling"
"""The product the claims of this section read."""


def _collapse(p, c):
    """The claim's network's collapse row at the claim's Gamma, or None."""
    return next((row for row in get(p, PRODUCT)["collapse"] if row["name"] == c.network_name
                 and same_gamma(row["gamma"], c.params["gamma"])), None)


def _deepest(row: dict) -> str | None:
    from ...analysis.crumpling import deepest_reading

    return deepest_reading(row.get("tau_c_by_reading") or {})


def _tau_c(p, c):
    """The paper's tau_c, "the duration of the collapse process", with its statistic
    (mean and standard deviation of 60 runs): the time from the disturbance until
    R_g^2/R^2 has passed the deepest threshold (the end of the collapse, the network
    crumpled), averaged over the replicas; where some replicas have not collapsed within
    the window, the restricted mean, said so with the censored count."""
    from ...analysis.crumpling import duration_mean

    row = _collapse(p, c)
    if row is None:
        return None, None, "not run"
    key = _deepest(row)
    if key is None:  # a product without the readings: its Kaplan-Meier median
        lo, hi = row["ci_low"], row["ci_high"]
        u = None if lo is None or hi is None or not (math.isfinite(lo) and math.isfinite(
            hi)) else (hi - lo) / 4
        return row["median_tau_c"], u, (f"(7,0), Kaplan-Meier median of {row['replicas']} "
                                        f"replicas, {row['collapsed']} collapsed within "
                                        f"{row['window']:g}")
    rd = row["tau_c_by_reading"][key]
    d = duration_mean(rd["times"], [not x for x in rd["censored"]], rd["window"])
    cens = (f"; {d['censored']} of {d['replicas']} censored at the window: a lower bound"
            if d["censored"] else "")
    return d["mean"], d["sem"], (
        f"(7,0), {d['statistic']} (sd {d['sd']:.3g}) over {d['replicas']} replicas of the "
        f"time until R_g^2/R^2 < {key} (the end of the collapse){cens}"), {
        "lower_bound": bool(d["censored"])}


def _tau_c_readings(p, c):
    """Every reading of tau_c, each with the paper's statistic (mean over the collapsed
    replicas) and the Kaplan-Meier median."""
    row = _collapse(p, c)
    if row is None or "tau_c_by_reading" not in row:
        return []
    paper, tol, unit = c.paper_value, c.tolerance, c.unit
    out = []
    for key, rd in row["tau_c_by_reading"].items():
        plateau = rd.get("plateau", DEFAULTS["crumpling"]["plateau"])
        what = ("the onset-to-end duration (deepest crossing minus the last time above "
                f"{plateau:g})" if key == "onset_to_end"
                else f"the first time R_g^2/R^2 < {key}")
        sd = rd["sd_collapsed"] if rd["sd_collapsed"] is not None else float("nan")
        n = max(rd["collapsed"], 1)
        censored = rd["collapsed"] < rd["replicas"]  # the means are then lower bounds
        out.append(Reading(f"{what}: mean over the {rd['collapsed']} of {rd['replicas']} "
                           "replicas collapsed (the paper's statistic)",
                           rd["mean_collapsed"], sd / math.sqrt(n), paper, tol, unit,
                           lower_bound=censored))
        lo, hi = rd["km_low"], rd["km_high"]
        u = (hi - lo) / 4 if lo is not None and hi is not None and \
            math.isfinite(lo) and math.isfinite(hi) else None
        out.append(Reading(f"{what}: Kaplan-Meier median (censored at {rd['window']:g})",
                           rd["km_median"], u, paper, tol, unit))
        out.append(Reading(f"{what}: restricted mean up to {rd['window']:g}",
                           rd["restricted_mean"], None, paper, tol, unit,
                           lower_bound=censored))
    return out


def _gamma_c_ratio(p, c):
    """The paper's Gamma_c ratio as it draws Gamma_c: where tau_c(Gamma) diverges, for
    networks of identical V (:func:`springflow.analysis.gamma_c.family_ratio`), the
    interval a bootstrap over networks and replicas; a product without it: the
    half-collapsed ratio."""
    fr = get(p, PRODUCT).get("gamma_c_family_ratio")
    if fr and fr.get("ratio") is not None:
        u = (fr["high"] - fr["low"]) / 4 if fr.get("low") is not None else None
        n = {f: len(k) for f, k in fr["networks"].items()}
        what = ("one network per family: the interval is over replicas only"
                if fr["single_network"] else
                f"{n.get('regular', 0)} regular and {n.get('amorphous', 0)} amorphous "
                "networks, interval over networks and replicas")
        size = "of identical V" if fr["size_matched"] else "NOT size-matched (no common V)"
        left = f"; left out (no regular network of their V): {', '.join(fr['left_out'])}" \
            if fr["left_out"] else ""
        why = "" if u is not None else (
            f"; no uncertainty: {fr.get('bootstrap_failed_fraction', 0):.0%} of the resampled "
            "divergence fits fail (more than 10%), a point value")
        return fr["ratio"], u, (f"where tau_c (to R_g^2/R^2 < {fr['threshold']}) diverges, "
                                f"networks {size}, {what}{left}{why}")
    return _gamma_c_half_ratio(p, c)


def _gamma_c_half_ratio(p, c):
    g = get(p, PRODUCT)["gamma_c"]
    if "regular" not in g or "amorphous" not in g:
        return None, None, ""
    bound = " (amorphous Gamma_c is an upper bound: the ratio is a lower bound)" if g[
        "amorphous"].get("upper_bound") else ""
    return g["regular"]["gamma_c"] / g["amorphous"]["gamma_c"], None, (
        f"Gamma_c regular {g['regular']['gamma_c']:.3g} / amorphous "
        f"{g['amorphous']['gamma_c']:.3g}{bound}")


def _gamma_c_ratio_readings(p, c):
    cp = get(p, PRODUCT)
    hv, hu, hw = _gamma_c_half_ratio(p, c)
    out = [Reading(f"half of the family's replicas collapsed within the window ({hw})",
                   hv, hu, c.paper_value, c.tolerance, c.unit)]
    for pr in (cp.get("gamma_c_family_ratio") or {}).get("pairs") or []:
        u = (pr["high"] - pr["low"]) / 4 if pr.get("low") is not None else None
        out.append(Reading(f"divergence, the V = {pr['V']} pair alone", pr["ratio"], u,
                           c.paper_value, c.tolerance, c.unit))
    return out + _gamma_c_pooled_readings(p, c)


def _gamma_c_pooled_readings(p, c):
    rows = get(p, PRODUCT).get("gamma_c_readings") or []
    fam = {(r.get("family"), r["reading"], r["threshold"]): r for r in rows if "family" in r}
    out = []
    for (f, reading, thr), r in sorted(fam.items(), key=lambda x: str(x[0])):
        if f != "regular":
            continue
        a = fam.get(("amorphous", reading, thr))
        if a is None or not r["gamma_c"] or not a["gamma_c"]:
            out.append(Reading(f"{reading}, tau_c threshold {thr}: regular / amorphous",
                               None, None, c.paper_value, c.tolerance, c.unit))
            continue
        ratio = r["gamma_c"] / a["gamma_c"]
        u = None
        if r.get("interval") and a.get("interval"):
            rel = np.hypot((r["high"] - r["low"]) / 4 / r["gamma_c"],
                           (a["high"] - a["low"]) / 4 / a["gamma_c"])
            u = ratio * rel
        note = "" if a["bracketed"] and r["bracketed"] else " (grid does not bracket 1/2)"
        out.append(Reading(f"{reading}, tau_c threshold {thr}: regular / amorphous, "
                           f"every network pooled{note}",
                           ratio, u, c.paper_value, c.tolerance, c.unit))
    return out


def _critical_strain(p, c):
    """sqrt(1/6) Gamma_c (the paper's Eq. ell), Gamma_c as the Gamma_c claim reads it: the
    family's mean of where tau_c diverges over its size-matched networks."""
    fr = get(p, PRODUCT).get("gamma_c_family_ratio") or {}
    gc = (fr.get("family_gamma_c") or {}).get(c.params["family"])
    if gc is not None:
        iv = (fr.get("family_interval") or {}).get(c.params["family"])
        u = None if not iv else float(np.sqrt(1 / 6) * (iv[1] - iv[0]) / 4)
        return float(np.sqrt(1 / 6) * gc), u, (
            f"sqrt(1/6) Gamma_c, Gamma_c = {gc:.3g} where tau_c diverges (mean over "
            f"{len(fr['networks'][c.params['family']])} networks; uncertainty: a quarter of "
            "its 95% bootstrap interval over networks and replicas"
            + ("" if iv else ", not estimated: under 90% of the resampled fits converge")
            + ")")
    g = get(p, PRODUCT)["gamma_c"].get(c.params["family"])
    if not g:
        return None, None, ""
    bound = " (an upper bound: the lowest Gamma tried)" if g.get("upper_bound") else ""
    return float(np.sqrt(1 / 6) * g["gamma_c"]), None, (
        f"sqrt(1/6) Gamma_c, Gamma_c = {g['gamma_c']:.3g}{bound}")


def _critical_strain_readings(p, c):
    """sqrt(1/6) Gamma_c under each Gamma_c reading, and the rms bond strain measured from
    bond lengths (against the relaxed lengths) at the grid Gamma nearest Gamma_c."""
    family, paper, tol, unit = c.params["family"], c.paper_value, c.tolerance, c.unit
    cp = get(p, PRODUCT)
    out = []
    for r in cp.get("gamma_c_readings") or []:
        if r.get("family") == family and r["threshold"] == "0.5":
            gc = r["gamma_c"]
            out.append(Reading(f"sqrt(1/6) Gamma_c, Gamma_c from {r['reading']} (tau_c "
                               "threshold 0.5)", None if gc is None else
                               float(np.sqrt(1 / 6) * gc), None, paper, tol, unit))
    g = cp["gamma_c"].get(family, {}).get("gamma_c")
    rows = [row for row in cp["collapse"] if row["family"] == family
            and (row.get("rms_bond_strain") or {}).get("mean") is not None]
    if g is not None and rows:
        near = min({row["gamma"] for row in rows}, key=lambda x: abs(x - g))
        v = [row["rms_bond_strain"]["mean"] for row in rows if row["gamma"] == near]
        out.append(Reading(f"rms bond strain from bond lengths against the relaxed "
                           f"lengths, t >= 100 before collapse (R_g^2/R^2 < 0.5), "
                           f"Gamma = {near:g} (nearest "
                           f"Gamma_c = {g:.3g}), {len(v)} networks", float(np.mean(v)),
                           None, paper, tol, unit))
    else:
        out.append(Reading("rms bond strain from bond lengths (needs the frames "
                           "observable in the family's crumpling scenes)", None, None,
                           paper, tol, unit))
    return out


def _tau_c_size(p, c):
    """How much tau_c moves with V over the regular (7,q) networks: at each Gamma where
    every one of them collapsed all its replicas within the window, the largest over the
    smallest mean duration (the tau_c claims' statistic); the median over those Gammas."""
    from ...analysis.crumpling import duration_mean

    rows = [r for r in get(p, PRODUCT)["collapse"] if r["family"] == "regular"
            and r.get("tau_c_by_reading")]
    names = {r["name"] for r in rows}
    if len(names) < 2:
        return None, None, "needs two regular networks of different V"
    spreads = []
    for g in sorted({r["gamma"] for r in rows}):
        at = [r for r in rows if r["gamma"] == g]
        if {r["name"] for r in at} != names:
            continue
        means = []
        for r in at:
            rd = r["tau_c_by_reading"][_deepest(r)]
            d = duration_mean(rd["times"], [not x for x in rd["censored"]], rd["window"])
            means.append((d["mean"], d["sem"]) if d["complete"] else None)
        if None not in means:
            hi, lo = max(means), min(means)
            # the largest over the smallest mean, its error from their standard errors
            spreads.append((g, hi[0] / lo[0],
                            hi[0] / lo[0] * np.hypot(hi[1] / hi[0], lo[1] / lo[0])))
    if not spreads:
        return None, None, "no Gamma at which every regular network collapsed completely"
    v = np.array([x for _, x, _ in spreads])
    k = int(np.argsort(v)[len(v) // 2])  # the median's own Gamma (the upper for an even count)
    Vs = sorted({r["V"] for r in rows})
    return float(np.median(v)), float(spreads[k][2]), (
        f"median over {len(v)} Gammas ({', '.join(f'{g:g}' for g, _, _ in spreads)}) of the "
        f"largest/smallest mean tau_c over {len(names)} networks, V {Vs[0]} to {Vs[-1]} "
        "(uncertainty: at the median's Gamma, from the two means' standard errors)")


SIZE_SLOPE_BAND = math.log(1 + band("almost unaffected").value) / math.log(3)
"""'almost unaffected by the system size': the words' band on a ratio (a quarter) as a
slope of log tau_c on log V over the factor of about 3 in V the families span:
|slope| <= log(1.25)/log(3) = 0.20."""


def size_slopes(p) -> list[dict]:
    """Per family and Gamma where every network of the family collapsed all its replicas
    (complete means, no censoring), the weighted least-squares slope of log tau_c against
    log V with its standard error (from the means' standard errors)."""
    from ...analysis.crumpling import duration_mean

    out = []
    rows = [r for r in get(p, PRODUCT)["collapse"] if r.get("tau_c_by_reading")]
    for fam in dict.fromkeys(r["family"] for r in rows):
        own = [r for r in rows if r["family"] == fam]
        names = {r["name"] for r in own}
        for g in sorted({r["gamma"] for r in own}):
            at = [r for r in own if r["gamma"] == g]
            pts = []
            for r in at:
                rd = r["tau_c_by_reading"][_deepest(r)]
                d = duration_mean(rd["times"], [not x for x in rd["censored"]], rd["window"])
                if d["complete"] and d["mean"] > 0 and d["sem"]:
                    pts.append((math.log(r["V"]), math.log(d["mean"]), d["sem"] / d["mean"]))
            if {r["name"] for r in at} != names or len(pts) != len(at) or len(
                    {x for x, _, _ in pts}) < 2:
                continue
            x, y, sy = (np.array(c) for c in zip(*pts, strict=True))
            w = 1 / sy ** 2
            S, Sx, Sy, Sxx, Sxy = w.sum(), w @ x, w @ y, w @ (x * x), w @ (x * y)
            det = S * Sxx - Sx * Sx
            slope = (S * Sxy - Sx * Sy) / det
            resid = y - (Sy - slope * Sx) / S - slope * x
            # networks scatter about the line more than their means' errors say: the
            # error grows by sqrt(reduced chi^2) when it is above 1
            chi2 = float(w @ (resid * resid)) / max(len(pts) - 2, 1)
            out.append({"family": fam, "gamma": g, "networks": len(pts),
                        "V": sorted(int(round(math.exp(v))) for v in x),
                        "slope": float(slope), "reduced_chi2": chi2,
                        "slope_err": float(math.sqrt(S / det * max(1.0, chi2)))})
    return out


def _tau_c_size_slope(p, c):
    """The primary: the slope of log tau_c on log V, per family and Gamma where every
    network of the family collapsed; the one whose 95% interval reaches farthest from 0
    (inside the band, every slope is; outside it, that one is)."""
    sl = size_slopes(p)
    if not sl:
        return None, None, "no family with two sizes collapsed completely at one Gamma"
    far = max(sl, key=lambda s: abs(s["slope"]) + 2 * s["slope_err"])
    fams = sorted({s["family"] for s in sl})
    return far["slope"], far["slope_err"], (
        f"d log tau_c / d log V over {len(sl)} (family, Gamma) pairs of {', '.join(fams)} "
        f"networks; the one reaching farthest from 0: {far['family']}, Gamma = "
        f"{far['gamma']:g}, V {far['V'][0]} to {far['V'][-1]} (weighted least squares, "
        "uncertainty from the means' standard errors, times sqrt(reduced chi^2) where the "
        "networks scatter more)")


def _tau_c_size_readings(p, c):
    out = [Reading(f"{s['family']}, Gamma = {s['gamma']:g}: slope of log tau_c on log V "
                   f"(V {s['V'][0]} to {s['V'][-1]}, {s['networks']} networks)", s["slope"],
                   s["slope_err"], c.paper_value, c.tolerance, c.unit, setup="paper")
           for s in size_slopes(p)]
    m, u, how = _tau_c_size(p, c)
    out.append(Reading(f"the largest over the smallest mean tau_c of the regular networks: "
                       f"{how}", m, u, 1.0, Tolerance("abs", 0.25), "1 (ratio)"))
    return out


CLAIMS = [
    Claim("tau_c_size", "III C", "the collapse time is almost unaffected by the system size",
          0.0, "1 (slope of log tau_c on log V)", Tolerance("abs", SIZE_SLOPE_BAND), PRODUCT,
          _tau_c_size_slope, readings=_tau_c_size_readings,
          previous="the largest over the smallest mean tau_c of the regular networks",
          words="almost unaffected",
          quote="The collapse time is almost unaffected by the system size.",
          statistic="tau_c(Gamma) curves of networks of several V, 60 runs each",
          depends_on=("tau_c_013", "tau_c_016")),
    Claim("tau_c_013", "III C", "collapse time of (7,0) at Gamma = 0.13 is about 1500",
          paper_value=paper(PRODUCT, "tau_c_7_0", "0.13"), unit="tau0",
          tolerance=TAU_C_TOLERANCE, product=PRODUCT, measure=_tau_c,
          readings=_tau_c_readings, network=REGULAR_7_0, params={"gamma": 0.13},
          words="read off a figure",
          quote=("As $\\Gamma$ is increased from $0.13$ to $0.16$, the value for $\\tau_c$ "
                 "decreases from $1500$ to $300$."),
          statistic="mean and standard deviation of 60 runs of \"the duration of the collapse "
                    "process\"",
          previous="the first time R_g^2/R^2 < 0.5: Kaplan-Meier median"),
    Claim("tau_c_016", "III C", "collapse time of (7,0) at Gamma = 0.16 is about 300",
          paper_value=paper(PRODUCT, "tau_c_7_0", "0.16"), unit="tau0",
          tolerance=TAU_C_TOLERANCE, product=PRODUCT, measure=_tau_c,
          readings=_tau_c_readings, network=REGULAR_7_0, params={"gamma": 0.16},
          words="read off a figure",
          quote=("As $\\Gamma$ is increased from $0.13$ to $0.16$, the value for $\\tau_c$ "
                 "decreases from $1500$ to $300$."),
          statistic="mean and standard deviation of 60 runs of \"the duration of the collapse "
                    "process\"",
          previous="the first time R_g^2/R^2 < 0.5: Kaplan-Meier median"),
    Claim("gamma_c_ratio", "III C", "Gamma_c of regular networks is 20% larger than of "
          "amorphous ones", paper_value=paper(PRODUCT, "gamma_c_regular_over_amorphous"),
          unit="1 (ratio)", tolerance=band("larger by"), product=PRODUCT,
          measure=_gamma_c_ratio, readings=_gamma_c_ratio_readings,
          words="larger by",
          quote=("$\\Gamma_c$ for regular spring networks is larger by $20\\%$ compared with "
                 "that for amorphous spring networks."),
          statistic="where tau_c(Gamma) diverges (the red vertical lines), networks of "
                    "identical V",
          previous="half of the family's replicas collapsed"),
    Claim("critical_strain_amorphous", "III C", "critical rms bond strain ~4% (amorphous)",
          0.04, "1 (strain)", STRAIN_TOLERANCE, PRODUCT, _critical_strain,
          readings=_critical_strain_readings, params={"family": "amorphous"},
          depends_on=("gamma_c_ratio",),
          words="= (two figures)",
          quote=("we obtain the critical values: $\\sqrt{\\langle \\Delta \\ell^2 "
                 "\\rangle_c}/\\ell_0 \\approx 4\\%$ and $4.8\\%$ for amorphous and regular "
                 "spring networks, respectively."),
          statistic="sqrt(1/6) Gamma_c (Eq. ell)"),
    Claim("critical_strain_regular", "III C", "critical rms bond strain ~4.8% (regular)",
          0.048, "1 (strain)", STRAIN_TOLERANCE, PRODUCT, _critical_strain,
          readings=_critical_strain_readings, params={"family": "regular"},
          depends_on=("gamma_c_ratio",),
          words="= (two figures)",
          quote=("we obtain the critical values: $\\sqrt{\\langle \\Delta \\ell^2 "
                 "\\rangle_c}/\\ell_0 \\approx 4\\%$ and $4.8\\%$ for amorphous and regular "
                 "spring networks, respectively."),
          statistic="sqrt(1/6) Gamma_c (Eq. ell)"),
]
