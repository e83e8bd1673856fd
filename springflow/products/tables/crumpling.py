"""The crumpling product's readings: tau_c per network and Gamma, the ratio of the
families' Gamma_c, the critical bond strain and the dependence of tau_c on V."""

from __future__ import annotations

import math

import numpy as np

from ...defaults import DEFAULTS
from . import bootstrap_reading, collect, reference, row

SIZE_RATIO_BAND = 0.25
"""The max/min reading of tau_c over V is judged against 1 with this band (the claim's
words, 'almost unaffected', on a ratio)."""


def _deepest(r: dict) -> str | None:
    from ...analysis.crumpling import deepest_reading

    return deepest_reading(r.get("tau_c_by_reading") or {})


def _mean(r: dict) -> dict:
    """The mean duration to the deepest threshold of a collapse row (restricted where some
    replicas outlived the window)."""
    from ...analysis.crumpling import duration_mean

    rd = r["tau_c_by_reading"][_deepest(r)]
    return duration_mean(rd["times"], [not x for x in rd["censored"]], rd["window"])


def _km_u(lo, hi):
    ok = lo is not None and hi is not None and math.isfinite(lo) and math.isfinite(hi)
    return (hi - lo) / 4 if ok else None


def tau_c(data: dict, products: dict) -> list[dict]:
    """Per network and Gamma: the paper's tau_c, "the duration of the collapse process"
    (mean over the replicas of the time until R_g^2/R^2 passes the deepest threshold;
    restricted, a lower bound, where some outlived the window)."""
    out = []
    for r in data["collapse"]:
        key, at = _deepest(r), {"network": r["name"], "gamma": r["gamma"]}
        if key is None:  # a product without the readings: its Kaplan-Meier median
            out.append(row("tau_c", "km_median", r["median_tau_c"],
                           _km_u(r["ci_low"], r["ci_high"]),
                           f"{r['name']}, Kaplan-Meier median of {r['replicas']} replicas, "
                           f"{r['collapsed']} collapsed within {r['window']:g}",
                           n=r["replicas"], **at))
            continue
        d = _mean(r)
        cens = (f"; {d['censored']} of {d['replicas']} censored at the window: a lower bound"
                if d["censored"] else "")
        out.append(row("tau_c", "mean_duration", d["mean"], d["sem"],
                       f"{r['name']}, {d['statistic']} (sd {d['sd']:.3g}) over "
                       f"{d['replicas']} replicas of the time until R_g^2/R^2 < {key} (the "
                       f"end of the collapse){cens}", n=d["replicas"], setup="paper",
                       lower_bound=bool(d["censored"]), **at))
    return out


def tau_c_readings(data: dict, products: dict) -> list[dict]:
    """Per network and Gamma, each threshold's mean over the collapsed replicas,
    Kaplan-Meier median and restricted mean."""
    return [x for r in data["collapse"] if r.get("tau_c_by_reading")
            for x in _tau_c_readings(r, {"network": r["name"], "gamma": r["gamma"]})]


def _tau_c_readings(r: dict, at: dict) -> list[dict]:
    out = []
    for key, rd in r["tau_c_by_reading"].items():
        plateau = rd.get("plateau", DEFAULTS["crumpling"]["plateau"])
        what = ("the onset-to-end duration (deepest crossing minus the last time above "
                f"{plateau:g})" if key == "onset_to_end"
                else f"the first time R_g^2/R^2 < {key}")
        sd = rd["sd_collapsed"] if rd["sd_collapsed"] is not None else float("nan")
        censored = rd["collapsed"] < rd["replicas"]  # the means are then lower bounds
        out.append(row("tau_c", f"mean_collapsed:{key}", rd["mean_collapsed"],
                       sd / math.sqrt(max(rd["collapsed"], 1)),
                       f"{what}: mean over the {rd['collapsed']} of {rd['replicas']} "
                       "replicas collapsed (the paper's statistic)", n=rd["collapsed"],
                       lower_bound=censored, **at))
        out.append(row("tau_c", f"km_median:{key}", rd["km_median"],
                       _km_u(rd["km_low"], rd["km_high"]),
                       f"{what}: Kaplan-Meier median (censored at {rd['window']:g})",
                       n=rd["replicas"], **at))
        out.append(row("tau_c", f"restricted_mean:{key}", rd["restricted_mean"], None,
                       f"{what}: restricted mean up to {rd['window']:g}", n=rd["replicas"],
                       lower_bound=censored, **at))
    return out


def _half_ratio(data: dict):
    g = data["gamma_c"]
    if "regular" not in g or "amorphous" not in g:
        return None
    bound = " (amorphous Gamma_c is an upper bound: the ratio is a lower bound)" if g[
        "amorphous"].get("upper_bound") else ""
    return g["regular"]["gamma_c"] / g["amorphous"]["gamma_c"], (
        f"Gamma_c regular {g['regular']['gamma_c']:.3g} / amorphous "
        f"{g['amorphous']['gamma_c']:.3g}{bound}")


def gamma_c_ratio(data: dict, products: dict) -> list[dict]:
    """Gamma_c of the regular family over the amorphous: where tau_c(Gamma) diverges for
    networks of identical V (the paper's red lines; interval from a bootstrap over networks
    and replicas), each V's pair alone, half of the family's replicas collapsed (over the
    window, and over shorter windows cut from the same replicas), and each pooled reading."""
    out = []
    fr = data.get("gamma_c_family_ratio")
    if fr and fr.get("ratio") is not None:
        u, iv = bootstrap_reading(fr["ratio"], fr.get("low"), fr.get("high"),
                                  fr.get("mc_interval"))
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
        out.append(row("gamma_c_ratio", "divergence", fr["ratio"], u,
                       f"where tau_c (to R_g^2/R^2 < {fr['threshold']}) diverges, networks "
                       f"{size}, {what}{left}{why}{_mc_words(fr, iv)}",
                       n=sum(n.values()), setup="paper", interval=iv))
    if (half := _half_ratio(data)) is not None:
        out.append(row("gamma_c_ratio", "half_collapsed", half[0], None,
                       f"half of the family's replicas collapsed within the window "
                       f"({half[1]})"))
    for pr in (fr or {}).get("pairs") or []:
        u, iv = bootstrap_reading(pr["ratio"], pr.get("low"), pr.get("high"),
                                  [pr.get("mc_low"), pr.get("mc_high")])
        out.append(row("gamma_c_ratio", f"divergence_pair:{pr['V']}", pr["ratio"], u,
                       f"divergence, the V = {pr['V']} pair alone{_mc_words(fr, iv)}",
                       V=pr["V"], interval=iv))
    return out + _pooled(data) + half_collapsed_by_window(data)


def _mc_words(fr: dict, interval: list | None) -> str:
    """How a bootstrap reading's interval is taken, in words."""
    if not interval:
        return ""
    return (f"; judged on its 95% percentile interval at its Monte Carlo extent over "
            f"{fr.get('bootstrap', '?')} resamples, [{interval[0]:.4g}, {interval[1]:.4g}]")


def _extent_u(x: dict) -> float:
    """A quarter of a Gamma_c reading's bootstrap interval, at its Monte Carlo extent where
    the product records one (the pooled ratio combines two such, symmetrically)."""
    lo, hi = x.get("mc_interval") or (x["low"], x["high"])
    return (max(hi, x["high"]) - min(lo, x["low"])) / 4


def _pooled(data: dict) -> list[dict]:
    rows = data.get("gamma_c_readings") or []
    fam = {(r.get("family"), r["reading"], r["threshold"]): r for r in rows if "family" in r}
    out = []
    for (f, reading, thr), r in sorted(fam.items(), key=lambda x: str(x[0])):
        if f != "regular":
            continue
        a = fam.get(("amorphous", reading, thr))
        stat = f"pooled:{reading}:{thr}"
        if a is None or not r["gamma_c"] or not a["gamma_c"]:
            out.append(row("gamma_c_ratio", stat, None, None,
                           f"{reading}, tau_c threshold {thr}: regular / amorphous"))
            continue
        ratio = r["gamma_c"] / a["gamma_c"]
        u = None
        if r.get("interval") and a.get("interval"):
            ur, ua = (_extent_u(x) for x in (r, a))
            u = ratio * np.hypot(ur / r["gamma_c"], ua / a["gamma_c"])
        note = "" if a["bracketed"] and r["bracketed"] else " (grid does not bracket 1/2)"
        out.append(row("gamma_c_ratio", stat, ratio, u,
                       f"{reading}, tau_c threshold {thr}: regular / amorphous, every "
                       f"network pooled{note}"))
    return out


def half_collapsed_by_window(data: dict) -> list[dict]:
    """The half-collapsed Gamma_c ratio with every run's window cut to a fraction of itself
    (the product's ``gamma_c.by_window_fraction``: the same replicas, censored earlier): how
    far that reading depends on the window (a sensitivity reading)."""
    g = data["gamma_c"]
    reg, am = (g.get(f, {}).get("by_window_fraction") or {} for f in ("regular", "amorphous"))
    out = []
    for frac in sorted((set(reg) & set(am)) - {"1"}, key=float):  # 1: the window itself
        r, a = reg[frac], am[frac]
        ok = r is not None and a is not None and math.isfinite(r) and math.isfinite(a) and a
        out.append(row("gamma_c_ratio", f"half_collapsed_window:{frac}", r / a if ok else None,
                       None, f"half of the family's replicas collapsed within {frac} of each "
                       "run's window (the same replicas, censored earlier; Gamma_c regular "
                       + (f"{r:.3g} / amorphous {a:.3g})" if ok else "or amorphous not "
                          "bracketed)"), window_fraction=float(frac)))
    return out


def critical_strain(data: dict, products: dict) -> list[dict]:
    """Per family: sqrt(1/6) Gamma_c (the paper's Eq. ell), Gamma_c as the Gamma_c ratio
    reads it (the family's mean of where tau_c diverges; half collapsed without it), under
    each other Gamma_c reading, and the rms bond strain measured from bond lengths at the
    grid Gamma nearest Gamma_c."""
    fr = data.get("gamma_c_family_ratio") or {}
    out = []
    for family in ("amorphous", "regular"):
        gc = (fr.get("family_gamma_c") or {}).get(family)
        if gc is not None:
            iv = (fr.get("family_interval") or {}).get(family)
            mc = (fr.get("family_mc_interval") or {}).get(family)
            u, own = bootstrap_reading(gc, *(iv or (None, None)), mc)
            s6 = float(np.sqrt(1 / 6))
            u = None if u is None else s6 * u
            own = own and [s6 * x for x in own]
            out.append(row("critical_strain", "divergence", float(np.sqrt(1 / 6) * gc), u,
                           f"sqrt(1/6) Gamma_c, Gamma_c = {gc:.3g} where tau_c diverges "
                           f"(mean over {len(fr['networks'][family])} networks; uncertainty: "
                           "a quarter of its 95% bootstrap interval over networks and "
                           "replicas" + ("" if iv else ", not estimated: under 90% of the "
                                         "resampled fits converge") + _mc_words(fr, own)
                           + ")", setup="paper", family=family, interval=own))
        g = data["gamma_c"].get(family)
        if g:
            bound = " (an upper bound: the lowest Gamma tried)" if g.get("upper_bound") else ""
            out.append(row("critical_strain", "half_collapsed",
                           float(np.sqrt(1 / 6) * g["gamma_c"]), None,
                           f"sqrt(1/6) Gamma_c, Gamma_c = {g['gamma_c']:.3g}{bound}",
                           family=family))
        out += _strain_readings(data, family)
    return out


def _strain_readings(data: dict, family: str) -> list[dict]:
    out = []
    for r in data.get("gamma_c_readings") or []:
        if r.get("family") == family and r["threshold"] == "0.5":
            gc = r["gamma_c"]
            out.append(row("critical_strain", f"from:{r['reading']}",
                           None if gc is None else float(np.sqrt(1 / 6) * gc), None,
                           f"sqrt(1/6) Gamma_c, Gamma_c from {r['reading']} (tau_c threshold "
                           "0.5)", family=family))
    g = data["gamma_c"].get(family, {}).get("gamma_c")
    rows = [r for r in data["collapse"] if r["family"] == family
            and (r.get("rms_bond_strain") or {}).get("mean") is not None]
    if g is not None and rows:
        near = min({r["gamma"] for r in rows}, key=lambda x: abs(x - g))
        v = [r["rms_bond_strain"]["mean"] for r in rows if r["gamma"] == near]
        out.append(row("critical_strain", "rms_bond_strain", float(np.mean(v)), None,
                       f"rms bond strain from bond lengths against the relaxed lengths, t >= "
                       f"100 before collapse (R_g^2/R^2 < 0.5), Gamma = {near:g} (nearest "
                       f"Gamma_c = {g:.3g}), {len(v)} networks", n=len(v), family=family))
    else:
        out.append(row("critical_strain", "rms_bond_strain", None, None,
                       "rms bond strain from bond lengths (needs the frames observable in "
                       "the family's crumpling scenes)", family=family))
    return out


def size_slopes(data: dict) -> list[dict]:
    """Per family and Gamma where every network of the family collapsed all its replicas
    (complete means, no censoring), the weighted least-squares slope of log tau_c against
    log V with its standard error (from the means' standard errors)."""
    out = []
    rows = [r for r in data["collapse"] if r.get("tau_c_by_reading")]
    for fam in dict.fromkeys(r["family"] for r in rows):
        own = [r for r in rows if r["family"] == fam]
        names = {r["name"] for r in own}
        for g in sorted({r["gamma"] for r in own}):
            at = [r for r in own if r["gamma"] == g]
            pts = []
            for r in at:
                d = _mean(r)
                if d["complete"] and d["mean"] > 0 and d["sem"]:
                    pts.append((math.log(r["V"]), math.log(d["mean"]), d["sem"] / d["mean"]))
            if {r["name"] for r in at} != names or len(pts) != len(at) or len(
                    {x for x, _, _ in pts}) < 2:
                continue
            out.append({"family": fam, "gamma": g, "networks": len(pts), **_slope(pts)})
    return out


def _slope(pts) -> dict:
    x, y, sy = (np.array(c) for c in zip(*pts, strict=True))
    w = 1 / sy ** 2
    # numpy's own sums, not BLAS's dot: ddot's kernel is chosen per CPU (OpenBLAS
    # DYNAMIC_ARCH), and its order of addition moved these slopes at 1e-13 between hosts
    S, Sx, Sy, Sxx, Sxy = (np.sum(v) for v in (w, w * x, w * y, w * (x * x), w * (x * y)))
    det = S * Sxx - Sx * Sx
    slope = (S * Sxy - Sx * Sy) / det
    resid = y - (Sy - slope * Sx) / S - slope * x
    # networks scatter about the line more than their means' errors say: the error grows
    # by sqrt(reduced chi^2) when it is above 1
    chi2 = float(np.sum(w * (resid * resid))) / max(len(pts) - 2, 1)
    return {"V": sorted(int(round(math.exp(v))) for v in x), "slope": float(slope),
            "reduced_chi2": chi2, "slope_err": float(math.sqrt(S / det * max(1.0, chi2)))}


def tau_c_size(data: dict, products: dict) -> list[dict]:
    """The slope of log tau_c on log V per family and Gamma (each a paper-setup reading),
    the one whose 95% interval reaches farthest from 0 (inside the band, every slope is;
    outside it, that one is), and the largest over the smallest mean tau_c of the regular
    networks (judged against 1)."""
    sl = size_slopes(data)
    out = []
    if sl:
        far = max(sl, key=lambda s: abs(s["slope"]) + 2 * s["slope_err"])
        fams = sorted({s["family"] for s in sl})
        out.append(row("tau_c_size", "slope_farthest", far["slope"], far["slope_err"],
                       f"d log tau_c / d log V over {len(sl)} (family, Gamma) pairs of "
                       f"{', '.join(fams)} networks; the one reaching farthest from 0: "
                       f"{far['family']}, Gamma = {far['gamma']:g}, V {far['V'][0]} to "
                       f"{far['V'][-1]} (weighted least squares, uncertainty from the means' "
                       "standard errors, times sqrt(reduced chi^2) where the networks "
                       "scatter more)", n=len(sl), setup="paper"))
    for s in sl:
        out.append(row("tau_c_size", f"slope:{s['family']}:{s['gamma']:g}", s["slope"],
                       s["slope_err"], f"{s['family']}, Gamma = {s['gamma']:g}: slope of log "
                       f"tau_c on log V (V {s['V'][0]} to {s['V'][-1]}, {s['networks']} "
                       "networks)", n=s["networks"], setup="paper", family=s["family"],
                       gamma=s["gamma"]))
    m, u, how = _max_over_min(data)
    out.append(row("tau_c_size", "max_over_min_regular", m, u,
                   f"the largest over the smallest mean tau_c of the regular networks: {how}",
                   reference=reference(1.0, "paper", "abs", SIZE_RATIO_BAND),
                   unit="1 (ratio)"))
    return out


def _max_over_min(data: dict):
    """At each Gamma where every regular network collapsed all its replicas within the
    window, the largest over the smallest mean duration; the median over those Gammas."""
    rows = [r for r in data["collapse"] if r["family"] == "regular"
            and r.get("tau_c_by_reading")]
    names = {r["name"] for r in rows}
    if len(names) < 2:
        return None, None, "needs two regular networks of different V"
    spreads = []
    for g in sorted({r["gamma"] for r in rows}):
        at = [r for r in rows if r["gamma"] == g]
        if {r["name"] for r in at} != names:
            continue
        means = [(d["mean"], d["sem"]) if (d := _mean(r))["complete"] else None for r in at]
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


def readings(data: dict, products: dict) -> list[dict]:
    """The crumpling product's table of readings (:mod:`springflow.products.tables`)."""
    return collect(data, products, (tau_c, tau_c_readings, gamma_c_ratio,
                                    critical_strain, tau_c_size))
