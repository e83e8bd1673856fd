"""What the spectra readings need beside the table: the spectral resolution, a bootstrap
over networks for ratios, and which spectra ran at a Gamma where the network crumples."""

from __future__ import annotations

import numpy as np

BOOTSTRAP, SEED = 2000, 0
"""Resamples (and their seed) of the bootstrap over networks behind a ratio's uncertainty."""


def resolution(row) -> float:
    """The line spacing 2 pi / T of a spectrum over the window [t0, t1] (1/tau0)."""
    w = row.get("window") or [0.0, 0.0]
    return 2 * np.pi / (w[1] - w[0]) if w[1] > w[0] else float("nan")


def period_error(row) -> float:
    """The period's resolution: P^2 / T from the frequency spacing 2 pi / T."""
    return row["period_M"] ** 2 * resolution(row) / (2 * np.pi)


def boot_ratio(hi: dict, lo: dict, paired: bool = True) -> float | None:
    """Standard deviation of median(hi) / median(lo) over a bootstrap of the networks
    ({name: value}; ``paired``: the same networks resampled on both sides)."""
    rng = np.random.default_rng(SEED)
    if paired:
        names = sorted(set(hi) & set(lo))
        if len(names) < 2:
            return None
        h, lw = np.array([hi[n] for n in names]), np.array([lo[n] for n in names])
        idx = rng.integers(0, len(names), (BOOTSTRAP, len(names)))
        r = np.median(h[idx], axis=1) / np.median(lw[idx], axis=1)
    else:
        h, lw = np.array(list(hi.values())), np.array(list(lo.values()))
        if len(h) < 2 or len(lw) < 2:
            return None
        r = (np.median(h[rng.integers(0, len(h), (BOOTSTRAP, len(h)))], axis=1)
             / np.median(lw[rng.integers(0, len(lw), (BOOTSTRAP, len(lw)))], axis=1))
    return float(np.std(r, ddof=1))


def crumpled(p, name: str, gamma: float) -> bool | None:
    """Whether the crumpling product's runs of network ``name`` collapsed at ``gamma``:
    half or more of its replicas at the largest Gamma <= ``gamma`` it ran (None: the
    crumpling product did not run that network at or below it). The spectra runs do not
    record R_g; the crumpling runs of the same network and Gamma are their statistics."""
    rows = [c for c in (p.get("crumpling") or {}).get("collapse", [])
            if c["name"] == name and c["gamma"] <= gamma + 1e-12]
    if not rows:
        return None
    g = max(c["gamma"] for c in rows)
    return bool(np.mean([c["fraction_collapsed"] for c in rows if c["gamma"] == g]) >= 0.5)


def crumpled_flags(p, rows) -> str:
    f = [r for r in rows if crumpled(p, r["name"], r["gamma"])]
    if not f:
        return "no run flagged as crumpled by the crumpling product"
    return (f"{len(f)} of {len(rows)} spectra at a Gamma where the crumpling product's runs "
            f"of the same network collapsed (flagged: "
            f"{', '.join(sorted({r['name'] + ' ' + format(r['gamma'], 'g') for r in f}))})")


