"""Gamma_c, the critical disturbance strength of crumpling: where half the replicas collapse
within the window (logistic fit) and where tau_c(Gamma) diverges (1/tau_c extrapolated to
zero), with bootstrap intervals over replicas; the ratio of two families' Gamma_c from
size-matched networks, bootstrapped over networks and replicas (:func:`family_ratio`)."""

from __future__ import annotations

import zlib

import numpy as np
from scipy import stats

from ..defaults import DEFAULTS
from .stats import bootstrap_interval, mc_interval


def critical_gamma(gammas: np.ndarray, fraction_collapsed: np.ndarray) -> float:
    """Gamma_c: the smallest Gamma at which at least half of the replicas collapse within the
    window, interpolated linearly in Gamma between the bracketing values (nan if never)."""
    g = np.asarray(gammas, float)
    f = np.asarray(fraction_collapsed, float)
    order = np.argsort(g)
    g, f = g[order], f[order]
    idx = np.flatnonzero(f >= 0.5)
    if len(idx) == 0:
        return float("nan")
    i = idx[0]
    if i == 0:
        return float(g[0])
    return float(g[i - 1] + (0.5 - f[i - 1]) * (g[i] - g[i - 1]) / (f[i] - f[i - 1]))


def first_replicas(row: dict, n: int) -> dict:
    """A collapse record cut to its first ``n`` replicas: ``replicas``, ``tau_c``,
    ``censored`` and every reading's ``times`` and ``censored`` (what the pooled readings
    use); the row itself when it has ``n``."""
    if row["replicas"] == n:
        return row
    out = {**row, "replicas": n, "tau_c": row["tau_c"][:n], "censored": row["censored"][:n],
           "cut_from": row["replicas"]}
    if "tau_c_by_reading" in row:
        out["tau_c_by_reading"] = {k: {**rd, "times": rd["times"][:n],
                                       "censored": rd["censored"][:n], "replicas": n}
                                   for k, rd in row["tau_c_by_reading"].items()}
    return out


def equal_prefix(rows: list[dict]) -> list[dict]:
    """Collapse records of several networks with, at each Gamma, the same replicas from
    each: the first n of every row, n the fewest any row of that Gamma ran.

    A sequential design (:mod:`springflow.analysis.sequential`) runs more replicas where a
    network's case is undecided; pooling unequal counts would weight a Gamma's networks
    by how undecided each was. Cutting to a common prefix keeps every network's weight
    equal (its first replicas are the fixed design's; so it does between scenes of
    different replica counts), and changes nothing when every row of a Gamma ran the same
    replicas."""
    least: dict[float, int] = {}
    for r in rows:
        least[r["gamma"]] = min(least.get(r["gamma"], r["replicas"]), r["replicas"])
    return [first_replicas(r, least[r["gamma"]]) for r in rows]


def fraction_collapsed_within(rows: list[dict], window_fraction: float
                              ) -> tuple[list[float], list[float]]:
    """(Gammas, fraction of replicas collapsed by ``window_fraction`` x each run's window)
    over ``rows`` of collapse records (``gamma``, ``replicas``, ``tau_c``, ``censored``,
    ``window``), pooling the rows of one Gamma."""
    gs = sorted({c["gamma"] for c in rows})
    f = []
    for g in gs:
        sel = [c for c in rows if c["gamma"] == g]
        n = sum(c["replicas"] for c in sel)
        k = sum(sum(1 for tc, cen in zip(c["tau_c"], c["censored"], strict=True)
                    if not cen and tc <= window_fraction * c["window"]) for c in sel)
        f.append(k / n)
    return gs, f


def gamma_c_by_window(rows: list[dict], fractions=(0.25, 0.5, 1.0)) -> dict:
    """Gamma_c (:func:`critical_gamma`) of pooled collapse records for windows cut to each
    fraction; ``upper_bound`` when half collapse already at the lowest Gamma (full window)."""
    out, f = {}, []
    for frac in fractions:
        gs, f = fraction_collapsed_within(rows, frac)
        out[f"{frac:g}"] = critical_gamma(gs, f)
    return {"gamma_c": out["1"], "by_window_fraction": out,
            "upper_bound": bool(f and f[0] >= 0.5)}


def _logistic_fit(g: np.ndarray, k: np.ndarray, n: np.ndarray) -> float:
    """Maximum-likelihood midpoint of p(Gamma) = 1/(1 + exp(-(Gamma - Gamma_c)/w))
    for k of n collapsed at each Gamma (nan if the data do not bracket 1/2)."""
    from scipy import optimize, special

    f = k / n
    if not (f.min() <= 0.5 <= f.max() and f.min() < f.max()):
        return float("nan")  # the grid does not bracket the transition
    span = g.max() - g.min()

    def nll(p):
        gc, logw = p
        w = np.exp(logw)
        u = (g - gc) / w
        z = np.clip(u, -50, 50)
        lp = -np.logaddexp(0, -z)
        lq = -np.logaddexp(0, z)
        # d(-log L)/dz = n sigma(z) - k; z = (Gamma - Gamma_c)/w, zero slope where clipped
        dz = (n * special.expit(z) - k) * (np.abs(u) < 50)
        return -np.sum(k * lp + (n - k) * lq), np.array([-dz.sum() / w, -(dz * z).sum()])

    start = [float(np.interp(0.5, np.sort(f), g[np.argsort(f)])), np.log(span / 10)]
    # the analytic gradient: a bootstrap of a few hundred fits per reading takes seconds
    res = optimize.minimize(nll, start, jac=True, method="BFGS", options={"gtol": 1e-9})
    gc = float(res.x[0])
    return gc if g.min() - span <= gc <= g.max() + span else float("nan")


def _logistic_fits(g: np.ndarray, k: np.ndarray, n: np.ndarray,
                   max_iter: int = 100) -> np.ndarray:
    """:func:`_logistic_fit` of many samples at once, (B, G) counts ``k`` of ``n`` (G,):
    Newton's method on the concave log-likelihood of logit p = b0 + b1 (Gamma - mean)/span
    (the same maximum, Gamma_c = mean - b0 span / b1), with step halving; a sample where it
    does not converge to b1 > 0 (separated data) is fitted by :func:`_logistic_fit`."""
    from scipy import special

    k = np.atleast_2d(np.asarray(k, float))
    f = k / n
    fmin, fmax = f.min(axis=1), f.max(axis=1)
    ok = (fmin <= 0.5) & (0.5 <= fmax) & (fmin < fmax)
    gm, span = g.mean(), g.max() - g.min()
    u = (g - gm) / span
    X = np.stack([np.ones_like(u), u], axis=1)  # (G, 2)

    def loglik(th, kk=k):
        z = th @ X.T
        return (kk * z - n * np.logaddexp(0, z)).sum(axis=1)

    start = np.array([float(np.interp(0.5, np.sort(fi), g[np.argsort(fi)])) for fi in f])
    th = np.stack([(gm - start) * 10 / span, np.full(len(k), 10.0)], axis=1)
    ll = loglik(th)
    converged = np.zeros(len(k), bool)
    for _ in range(max_iter):
        p = special.expit(th @ X.T)
        grad = (k - n * p) @ X  # (B, 2)
        W = n * p * (1 - p)
        # (the tiny ridge keeps separated samples, p -> 0 or 1 everywhere, solvable; they
        # do not converge and are refitted below)
        H = np.einsum("bg,gi,gj->bij", W, X, X) + 1e-12 * n.max() * np.eye(2)
        step = np.linalg.solve(H, grad[:, :, None])[:, :, 0]
        t = np.ones(len(k))
        new = th + step
        lnew = loglik(new)
        for _ in range(30):  # halve the steps that lower the likelihood
            worse = lnew < ll - 1e-12 * np.abs(ll)
            if not worse.any():
                break
            t[worse] /= 2
            new[worse] = th[worse] + t[worse, None] * step[worse]
            lnew[worse] = loglik(new[worse], k[worse])
        converged = np.abs(new - th).max(axis=1) < 1e-11 * (1 + np.abs(th).max(axis=1))
        th, ll = new, lnew
        if converged[ok].all():
            break
    with np.errstate(divide="ignore", invalid="ignore"):
        gc = gm - th[:, 0] * span / th[:, 1]
    good = ok & converged & (th[:, 1] > 0) & np.isfinite(gc)
    out = np.full(len(k), np.nan)
    inside = good & (g.min() - span <= gc) & (gc <= g.max() + span)
    out[inside] = gc[inside]
    for b in np.flatnonzero(ok & ~good):
        out[b] = _logistic_fit(g, k[b], n)
    return out


def _divergence_fit(g: np.ndarray, tau: np.ndarray) -> float:
    """Gamma where a straight line through 1/tau_c against Gamma reaches zero (nan with
    fewer than two finite points or a non-positive slope)."""
    ok = np.isfinite(tau) & (tau > 0)
    if ok.sum() < 2:
        return float("nan")
    fit = stats.linregress(g[ok], 1.0 / tau[ok])
    if not fit.slope > 0:
        return float("nan")
    return float(-fit.intercept / fit.slope)


def gamma_c_readings(rows: list[dict], threshold: str,
                     min_replicas: int = DEFAULTS["crumpling"]["min_replicas_interval"],
                     bootstrap: int = DEFAULTS["crumpling"]["bootstrap"],
                     seed: int = 0) -> dict[str, dict]:
    """Gamma_c of pooled collapse records (``gamma``, ``tau_c_by_reading[threshold]`` with
    ``times``, ``censored``) under two readings: ``half_collapsed`` (logistic fit of the
    fraction collapsed within the window) and ``divergence`` (where 1/tau_c, the mean over
    collapsed replicas, extrapolates to zero). Intervals are percentile bootstraps over
    replicas (resampled within each Gamma) when every Gamma has at least ``min_replicas``
    replicas; otherwise the value is a point estimate (``interval: false``)."""
    gs, per = _network_samples(rows, threshold)
    n = np.array([len(t) for t, _ in per], float)
    tau_of = _mean_tau

    k0 = np.array([c.sum() for _, c in per], float)
    point = (_logistic_fit(gs, k0, n), _divergence_fit(gs, tau_of(per)))
    interval = bool(len(gs) and n.min() >= min_replicas)
    lows, highs, mcs = [None, None], [None, None], [None, None]
    if interval:
        rng = np.random.default_rng(seed)
        ks, div = np.empty((bootstrap, len(gs))), np.empty(bootstrap)
        for i in range(bootstrap):
            res = []
            for t, c in per:
                idx = rng.integers(0, len(t), len(t))
                res.append((t[idx], c[idx]))
            ks[i] = [c.sum() for _, c in res]
            div[i] = _divergence_fit(gs, tau_of(res))
        # every resample's logistic fit at once (the same maximum as _logistic_fit's)
        b = np.stack([_logistic_fits(gs, ks, n), div], axis=1)
        for j in range(2):
            col = b[:, j][np.isfinite(b[:, j])]
            if len(col) >= 0.9 * bootstrap:
                lows[j], highs[j] = (float(v) for v in np.percentile(col, [2.5, 97.5]))
                mcs[j] = mc_interval(col)
    fk = [float(c.mean()) if len(c) else float("nan") for _, c in per]
    return {name: {"gamma_c": None if not np.isfinite(point[j]) else float(point[j]),
                   "low": lows[j], "high": highs[j], "mc_interval": mcs[j],
                   "interval": interval and lows[j] is not None,
                   "replicas_per_gamma": n.tolist(), "gammas": gs.tolist(),
                   "fraction_collapsed": fk,
                   "bracketed": bool(fk and min(fk) < 0.5 <= max(fk))}
            for j, name in enumerate(("half_collapsed", "divergence"))}


def _network_samples(rows: list[dict], threshold: str) -> tuple[np.ndarray, list]:
    """(Gammas, [(times, collapsed)] per Gamma) of one network's collapse records."""
    gs = np.array(sorted({r["gamma"] for r in rows}), float)
    at = [[r["tau_c_by_reading"][threshold] for r in rows if r["gamma"] == g] for g in gs]
    return gs, [(np.array([t for rd in rds for t in rd["times"]], float),
                 np.array([not x for rd in rds for x in rd["censored"]], bool)) for rds in at]


def _mean_tau(samples) -> np.ndarray:
    return np.array([t[c].mean() if c.any() and c.mean() >= 0.5 else np.nan
                     for t, c in samples])


def _ratio(a: float, b: float) -> float:  # a / b where both are finite and b > 0
    return a / b if np.isfinite(a) and np.isfinite(b) and b > 0 else float("nan")


def _family_value(values) -> float:
    """A family's Gamma_c: the mean over its networks (nan if any is not finite)."""
    return float(np.mean(values)) if len(values) and np.isfinite(values).all() else np.nan


def _family_resamples(names: list[str], picks: np.random.Generator, resampled,
                      bootstrap: int) -> np.ndarray:
    """A family's Gamma_c over ``bootstrap`` resamples: its networks drawn with
    replacement (``picks``), each draw of a network with a replica resample of its own
    (``resampled(name, size)``), the family's value the mean over the draws (nan where
    any fit failed)."""
    idx = picks.integers(0, len(names), (bootstrap, len(names)))
    vals = np.empty(idx.shape)
    for j, k in enumerate(names):
        hit = idx == j
        vals[hit] = resampled(k, int(hit.sum()))
    return vals.mean(axis=1)


def _resampled_tau(per: list, size: int, rng: np.random.Generator) -> np.ndarray:
    """(size, Gammas) mean collapse times of replica resamples (within each Gamma), as
    :func:`_mean_tau` takes them: nan where fewer than half collapsed."""
    out = np.full((size, len(per)), np.nan)
    for j, (t, c) in enumerate(per):
        idx = rng.integers(0, len(t), (size, len(t)))
        cc = c[idx]
        k = cc.sum(axis=1)
        ok = (k > 0) & (k >= 0.5 * len(t))
        out[ok, j] = (t[idx] * cc).sum(axis=1)[ok] / k[ok]
    return out


def _divergence_fits(g: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """:func:`_divergence_fit` of each row of ``tau`` (resamples x Gammas) at once: the
    least-squares line through 1/tau_c against Gamma over each row's finite points, where
    it reaches zero (nan with fewer than two points or a non-positive slope)."""
    ok = np.isfinite(tau) & (tau > 0)
    w = ok.astype(float)
    n = w.sum(axis=1)
    y = np.where(ok, 1.0 / np.where(ok, tau, 1.0), 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        xm = (w * g).sum(axis=1) / n
        ym = (w * y).sum(axis=1) / n
        dx = (g - xm[:, None]) * w
        slope = (dx * (y - ym[:, None])).sum(axis=1) / (dx * dx).sum(axis=1)
        out = xm - ym / slope
    out[(n < 2) | ~(slope > 0)] = np.nan
    return out


def _stream(seed: int, key: str) -> np.random.Generator:
    """The resampling stream of one family or network: seeded by (seed, its name)."""
    return np.random.default_rng([int(seed), zlib.crc32(key.encode())])


def _pairs(num: list[str], den: list[str], nets: dict, point: dict, resampled,
           n_boot: int, sizes: set) -> list[dict]:
    """The ratio for each V both families have, with its replica bootstrap (the percentile
    interval and its Monte Carlo extent, :func:`springflow.analysis.stats.mc_interval`)."""
    out = []
    for V in sorted({nets[k]["V"] for k in den} & sizes):
        a = [k for k in num if nets[k]["V"] == V]
        b_ = [k for k in den if nets[k]["V"] == V]
        pr = _ratio(_family_value([point[k] for k in a]), _family_value([point[k] for k in b_]))
        num_b = np.mean([resampled(k, n_boot) for k in a], axis=0)
        den_b = np.mean([resampled(k, n_boot) for k in b_], axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            pb = np.where(den_b > 0, num_b / den_b, np.nan)
        pb = pb[np.isfinite(pb)]
        mc = mc_interval(pb)  # None with fewer than two finite resamples
        out.append({"V": V, "ratio": None if not np.isfinite(pr) else float(pr),
                    "low": float(np.percentile(pb, 2.5)) if len(pb) else None,
                    "high": float(np.percentile(pb, 97.5)) if len(pb) else None,
                    "mc_low": mc[0] if mc else None, "mc_high": mc[1] if mc else None,
                    "networks": a + b_})
    return out


def family_ratio(collapse: list[dict], threshold: str, numerator: str = "regular",
                 denominator: str = "amorphous",
                 bootstrap: int = DEFAULTS["crumpling"]["ratio_bootstrap"],
                 seed: int = 0) -> dict:
    """The ratio of two families' Gamma_c where tau_c(Gamma) diverges (the paper's red
    lines: :func:`_divergence_fit` per network, the family's value the mean over its
    networks), from size-matched networks only: the ``denominator`` family's networks whose
    V one of the ``numerator``'s has (others are listed as left out; when none matches,
    all are used and ``size_matched`` is false).

    The interval is a percentile bootstrap over networks (resampled within each family)
    and, inside each network, over replicas (resampled within each Gamma); with one network
    in a family it covers replicas only (``single_network``). ``pairs``: the ratio for each
    V both families have, with its replica bootstrap. Each family draws from its own
    stream and each network from its own (seeded by ``seed`` and the name), so one
    family's interval depends on its own data alone. ``mc_interval``,
    ``family_mc_interval`` and the pairs' ``mc_low``/``mc_high`` are the intervals at their
    Monte Carlo extent (:func:`springflow.analysis.stats.mc_interval`), on which the
    report judges them.
    """
    nets: dict[str, dict] = {}
    for r in collapse:
        if r["family"] in (numerator, denominator):
            nets.setdefault(r["name"], {"family": r["family"], "V": r["V"], "rows": []})
            nets[r["name"]]["rows"].append(r)
    sizes = {n["V"] for n in nets.values() if n["family"] == numerator}
    den = [k for k, n in nets.items() if n["family"] == denominator]
    matched = [k for k in den if nets[k]["V"] in sizes]
    left_out = sorted(set(den) - set(matched)) if matched else []
    fam = {numerator: [k for k, n in nets.items() if n["family"] == numerator],
           denominator: matched or den}
    data = {k: _network_samples(nets[k]["rows"], threshold) for f in fam.values() for k in f}
    point = {k: _divergence_fit(gs, _mean_tau(per)) for k, (gs, per) in data.items()}
    # one stream per family (its networks' picks) and per network (its replicas): a
    # family's resamples depend on its own data alone, so a change to the other family's
    # runs leaves them, and that family's interval, as they were
    picks = {f: _stream(seed, f) for f in fam}
    streams = {k: _stream(seed, k) for k in data}

    def resampled(k, size):  # (size,) divergence fits of replica resamples of network k
        return _divergence_fits(data[k][0], _resampled_tau(data[k][1], size, streams[k]))

    out = {"reading": "divergence", "threshold": threshold,
           "networks": {f: ks for f, ks in fam.items()}, "left_out": left_out,
           "size_matched": bool(matched),
           "per_network": {k: {"V": nets[k]["V"], "family": nets[k]["family"],
                               "gamma_c": None if not np.isfinite(point[k]) else point[k]}
                           for k in data}}
    if not fam[numerator] or not fam[denominator]:
        return {**out, "ratio": None, "low": None, "high": None, "pairs": [],
                "single_network": None}
    num = _family_value([point[k] for k in fam[numerator]])
    dnm = _family_value([point[k] for k in fam[denominator]])
    ratio = _ratio(num, dnm)
    fam_boots = {f: _family_resamples(ks, picks[f], resampled, bootstrap)
                 for f, ks in fam.items()}
    with np.errstate(invalid="ignore", divide="ignore"):
        boots = np.where(fam_boots[denominator] > 0,
                         fam_boots[numerator] / fam_boots[denominator], np.nan)
    ok = boots[np.isfinite(boots)]
    # each family's Gamma_c interval from the same resamples (the critical strains read it)
    out["family_interval"] = {f: bootstrap_interval(v) for f, v in fam_boots.items()}
    out["family_mc_interval"] = {f: mc_interval(v) for f, v in fam_boots.items()}
    out["bootstrap_failed_fraction"] = float(1 - len(ok) / bootstrap)
    out["bootstrap"] = int(bootstrap)
    out["mc_interval"] = mc_interval(boots)
    low, high = bootstrap_interval(boots) or (None, None)
    pairs = _pairs(fam[numerator], fam[denominator], nets, point, resampled,
                   max(bootstrap // 4, 50), sizes)
    out["family_gamma_c"] = {f: None if not np.isfinite(v) else v
                             for f, v in ((numerator, num), (denominator, dnm))}
    return {**out, "ratio": None if not np.isfinite(ratio) else float(ratio),
            "low": low, "high": high, "pairs": pairs,
            "single_network": min(len(fam[numerator]), len(fam[denominator])) == 1}
