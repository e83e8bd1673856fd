"""A sequential design for crumpling scenes: replicas in batches, more only while the
case's reading is undecided.

A crumpling claim reads two things of each (network, Gamma): which side of one half its
collapsed fraction lies (the logistic Gamma_c, and whether the Gamma enters the
divergence fit at all: :func:`springflow.analysis.gamma_c._mean_tau` uses a Gamma only
when at least half of its replicas collapsed), and, where more than half collapse, the
mean collapse time to the deepest threshold (1/tau_c in the divergence fit; the paper's
tau_c). A case is *decided* after a batch when

* the exact (Clopper--Pearson) ``confidence`` interval of its collapsed fraction lies
  entirely below or entirely above one half, and
* where it lies above, the relative standard error of the mean collapse time over the
  collapsed replicas is at most ``precision``.

Batches are prefixes of the fixed design's replicas (replica k is seeded by (seed, k)
alone: :func:`springflow.dynamics.disturbance.replica_rng`), so a decided case ran exactly
the first replicas a fixed design of ``replicas`` would have run, and an undecided one
runs all of them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Decision:
    """The state of one case after a batch.

    Attributes
    ----------
    decided : no further batch is needed
    reason : why (or why not), in words
    replicas, collapsed : replicas run so far and how many collapsed within the window
    fraction_low, fraction_high : the exact interval of the collapsed fraction
    relative_sem : standard error of the mean collapse time over its mean (collapsed
        replicas; None with fewer than two)
    """

    decided: bool
    reason: str
    replicas: int
    collapsed: int
    fraction_low: float
    fraction_high: float
    relative_sem: float | None


TABLE_CONFIDENCE = 0.95
"""The confidence of the design's decisions (:func:`decide`'s default), the one
:mod:`springflow.analysis.exact_interval_table` holds."""


def _check_counts(k: int, n: int) -> None:
    """Refuse a count the interval has no meaning for (k collapsed of n replicas)."""
    if not 0 <= k <= n or n < 1:
        raise ValueError(f"need 0 <= k <= n and n >= 1, got k={k}, n={n}")


def exact_interval(k: int, n: int, confidence: float = TABLE_CONFIDENCE) -> tuple[float, float]:
    """The exact (Clopper--Pearson) two-sided ``confidence`` interval of a binomial
    proportion k/n: the numbers of ``scipy.stats.binomtest(k, n).proportion_ci(confidence,
    method="exact")``.

    At the design's confidence (0.95) and n up to the table's ``MAX_N`` (60) they are read
    from :mod:`springflow.analysis.exact_interval_table`, which :func:`interval_table_source`
    wrote from :func:`scipy_exact_interval`: an NVE job of the sequential design then
    imports no scipy, whose special functions and root finder cost it about 0.5 s (a test
    holds the table equal to ``binomtest`` to the bit). Any other (confidence, n) is
    computed by :func:`scipy_exact_interval`.
    """
    _check_counts(k, n)
    if confidence == TABLE_CONFIDENCE:
        from .exact_interval_table import HIGH, LOW, MAX_N

        if n <= MAX_N:
            return LOW[n][k], HIGH[n][k]
    return scipy_exact_interval(k, n, confidence)


def scipy_exact_interval(k: int, n: int, confidence: float) -> tuple[float, float]:
    """:func:`exact_interval` as scipy 1.17's ``binomtest`` computes it: Brent's root of
    the binomial tail (scipy.special's boost binomial distribution), without importing
    scipy.stats (tests hold the two equal to the bit for every k <= n <= 60)."""
    from scipy.optimize import brentq
    from scipy.special import _ufuncs  # binom.cdf and binom.sf of scipy.stats are these

    _check_counts(k, n)
    alpha = (1.0 - confidence) / 2.0
    lo = 0.0 if k == 0 else brentq(lambda p: _ufuncs._binom_sf(k - 1, n, p) - alpha, 0, 1)
    hi = 1.0 if k == n else brentq(lambda p: _ufuncs._binom_cdf(k, n, p) - alpha, 0, 1)
    return float(lo), float(hi)


def interval_table_source(max_n: int = 60) -> str:
    """The text of :mod:`springflow.analysis.exact_interval_table`: LOW[n][k] and
    HIGH[n][k] of :func:`scipy_exact_interval` at :data:`TABLE_CONFIDENCE` for every
    k <= n <= ``max_n`` (row 0 empty), each float written exactly (``repr``)."""
    import textwrap

    import scipy

    rows = [[scipy_exact_interval(k, n, TABLE_CONFIDENCE) for k in range(n + 1)]
            for n in range(1, max_n + 1)]

    def table(i: int) -> str:
        lines = ["(", "    (),"]
        for row in rows:
            lines += textwrap.wrap(", ".join(repr(r[i]) for r in row) + ",",
                                   width=99, initial_indent="    (",
                                   subsequent_indent="     ", break_long_words=False)
            lines[-1] += "),"
        return "\n".join(lines + [")"])

    return (f'"""Exact (Clopper--Pearson) {TABLE_CONFIDENCE:.0%} intervals of a binomial '
            f"proportion k/n,\nk <= n <= {max_n}: LOW[n][k], HIGH[n][k].\n\n"
            f"Written by ``python -m springflow.analysis.sequential`` with scipy "
            f"{scipy.__version__}\n(:func:`springflow.analysis.sequential."
            "interval_table_source`); do not edit.\ntests/test_sequential.py holds every "
            'entry equal to scipy.stats.binomtest to the bit."""\n\n'
            f"MAX_N = {max_n}\nLOW = {table(0)}\nHIGH = {table(1)}\n")


def decide(times, collapsed, precision: float, confidence: float = TABLE_CONFIDENCE) -> Decision:
    """Whether a case with collapse ``times`` (tau0, one per replica run so far) and
    ``collapsed`` flags (False: censored at the window) needs another batch.

    Parameters
    ----------
    times : (n,) collapse times to the deepest threshold, tau0
    collapsed : (n,) bool
    precision : largest relative standard error of the mean collapse time (collapsed
        replicas) of a case more than half of whose replicas collapse
    confidence : of the collapsed fraction's exact binomial interval
    """
    t = np.asarray(times, float)
    c = np.asarray(collapsed, bool)
    n, k = len(t), int(c.sum())
    if n == 0:
        raise ValueError("decide: no replica has run")
    if not 0 < precision:
        raise ValueError(f"precision must be > 0, got {precision!r}")
    lo, hi = exact_interval(k, n, confidence)
    rsem = None
    if k >= 2:
        tc = t[c]
        rsem = float(tc.std(ddof=1) / np.sqrt(k) / tc.mean())
    if hi < 0.5:
        return Decision(True, f"collapsed fraction below one half ({k} of {n}, "
                        f"{confidence:.0%} interval [{lo:.2f}, {hi:.2f}])", n, k, lo, hi, rsem)
    if lo <= 0.5:
        return Decision(False, f"collapsed fraction undecided against one half ({k} of {n}, "
                        f"[{lo:.2f}, {hi:.2f}])", n, k, lo, hi, rsem)
    if rsem is not None and rsem <= precision:
        return Decision(True, f"more than half collapsed ({k} of {n}) and the mean collapse "
                        f"time known to {rsem:.1%} <= {precision:.1%}", n, k, lo, hi, rsem)
    return Decision(False, f"mean collapse time known to {rsem:.1%} > {precision:.1%}"
                    if rsem is not None else "fewer than two collapsed", n, k, lo, hi, rsem)


def batch_sizes(replicas: int, batch: int) -> list[int]:
    """The batches of a design of at most ``replicas`` replicas in batches of ``batch``:
    each full, the last what remains (``batch`` >= ``replicas``: the fixed design)."""
    if not (isinstance(replicas, int) and replicas >= 1 and isinstance(batch, int)
            and batch >= 1):
        raise ValueError(f"replicas and batch must be positive integers, got {replicas!r} "
                         f"and {batch!r}")
    full, rest = divmod(replicas, batch)
    return [batch] * full + ([rest] if rest else [])


def replicas_needed(times, collapsed, replicas: int, batch: int, precision: float,
                    confidence: float = TABLE_CONFIDENCE) -> tuple[int, Decision]:
    """(replicas the sequential design runs, its last decision) for a case whose fixed
    design of ``replicas`` gave ``times`` and ``collapsed`` in replica order: the first
    batch boundary at which :func:`decide` says decided, else all of them. Exact for the
    design's own runs, whose batches are the fixed design's first replicas."""
    t, c = np.asarray(times, float), np.asarray(collapsed, bool)
    if len(t) < replicas:
        raise ValueError(f"replicas_needed: {len(t)} replicas given, the design has "
                         f"{replicas}")
    n = 0
    for size in batch_sizes(replicas, batch):
        n += size
        d = decide(t[:n], c[:n], precision, confidence)
        if d.decided:
            return n, d
    return n, d


if __name__ == "__main__":
    from pathlib import Path

    from ..io import write_text

    write_text(Path(__file__).with_name("exact_interval_table.py"), interval_table_source())
