"""What a claim is: its record, its readings, its tolerance and the verdict rule.

A claim is one declarative record (:class:`Claim`): the paper's words and section, the
paper's value, its unit and band, its kind, the claims it depends on, and selectors
(:class:`Select`) into the products' table of readings for its primary and further
readings. The claims are data in :mod:`.claims`, one module per section of the paper; the
measurements are the products' (:mod:`springflow.products.tables`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

VERDICTS = ("agrees", "disagrees", "inconclusive", "not measured", "not comparable")

INTERVAL_SIGMAS = 2.0
"""A primary's 95% interval: its measured value +- this many standard uncertainties."""


@dataclass(frozen=True)
class Tolerance:
    """The band of values the paper's words allow around its value (an equivalence band).

    kind: "abs" ([p - value, p + value]), "rel" ([p - value |p|, p + value |p|]),
    "log" ([p / 10^value, p 10^value]), "max" ((-inf, p + value]: the paper gives a bound),
    "min" ([p - value, inf): the paper says the quantity is larger than p). An uncertainty
    never widens the band: it makes the measurement's interval, which must lie inside the
    band to agree (:func:`verdict`).
    """

    kind: str
    value: float

    def band(self, paper: float) -> tuple[float, float]:
        """(low, high) of the band around the paper's value ``paper``."""
        p, t = float(paper), float(self.value)
        if self.kind == "abs":
            return p - t, p + t
        if self.kind == "rel":
            return p - t * abs(p), p + t * abs(p)
        if self.kind == "log":
            return p / 10 ** t, p * 10 ** t
        if self.kind == "max":
            return -math.inf, p + t
        if self.kind == "min":
            return p - t, math.inf
        raise ValueError(f"unknown tolerance kind {self.kind!r}")

    def describe(self) -> str:
        return {"abs": f"band paper +- {self.value:g}",
                "rel": f"band paper x (1 +- {self.value:g})",
                "log": f"band paper x 10^(+-{self.value:g})",
                "max": f"band measured <= paper + {self.value:g}",
                "min": f"band measured >= paper - {self.value:g}"}[self.kind] + \
            " (agrees: the 95% interval inside it; disagrees: outside it)"


def interval(measured: float, uncertainty: float | None) -> tuple[float, float]:
    """The measurement's 95% interval: measured +- 2 uncertainties (the measured value
    alone where it carries no uncertainty: a count, a construction, one relaxed shape)."""
    m = float(measured)
    u = 0.0 if uncertainty is None or not math.isfinite(uncertainty) else abs(uncertainty)
    return m - INTERVAL_SIGMAS * u, m + INTERVAL_SIGMAS * u


def verdict(measured: float | None, paper: float, tol: Tolerance,
            uncertainty: float | None = None, lower_bound: bool = False,
            own_interval: tuple[float, float] | None = None) -> tuple[str, str]:
    """(verdict, reason) by the equivalence rule: 'agrees' when the measurement's 95%
    interval (:func:`interval`) lies inside the band (:meth:`Tolerance.band`),
    'disagrees' when it lies wholly outside, 'inconclusive' when it straddles an edge
    (the reason says how many times the sample would decide it); 'not measured' without a
    finite measurement. More noise widens the interval, never the band: it can move a
    verdict to inconclusive, never to agrees. ``lower_bound``: the measurement bounds the
    quantity from below (a mean restricted to a window some replicas outlived); it decides
    only where the bound alone does (agrees with a band open above, disagrees when its
    interval lies above the band). ``own_interval``: the measurement's own 95% interval,
    where it is not the value +- 2 uncertainties (a percentile bootstrap, at its Monte
    Carlo extent); it must contain the value."""
    if measured is None or (isinstance(measured, float) and not math.isfinite(measured)):
        return "not measured", "the workflow's products hold no finite value for it"
    lo, hi = tol.band(paper)
    a, b = interval(measured, uncertainty) if own_interval is None else own_interval
    if not a <= measured <= b:
        raise ValueError(f"interval [{a}, {b}] does not contain the value {measured}")
    if lower_bound:
        if a > hi:
            return "disagrees", human_reason(float(measured), float(paper), tol, (a, b),
                                             (lo, hi)) + "; a lower bound, above the band"
        if a >= lo and not math.isfinite(hi):
            return "agrees", ""
        return "inconclusive", (f"measured {float(measured):.4g} is a lower bound (censored "
                                f"at the window): the quantity may lie anywhere above "
                                f"{a:.4g}, inside or beyond the band "
                                f"[{lo:.4g}, {hi:.4g}]; a longer window would decide it")
    if lo <= a and b <= hi:
        return "agrees", ""
    if b < lo or a > hi:
        return "disagrees", human_reason(float(measured), float(paper), tol, (a, b),
                                         (lo, hi))
    return "inconclusive", undecided_reason(float(measured), (a, b), (lo, hi))


def sample_factor(measured: float, iv: tuple[float, float],
                  band: tuple[float, float]) -> float:
    """How many times the present sample would shrink the interval (as 1/sqrt(n)) until it
    no longer straddles the band's nearest edge: inf when the value sits on the edge."""
    half = (iv[1] - iv[0]) / 2
    edges = [e for e in band if math.isfinite(e)]
    margin = min(abs(measured - e) for e in edges)
    return math.inf if margin == 0 else max(1.0, (half / margin) ** 2)


def undecided_reason(m: float, iv: tuple[float, float], band: tuple[float, float]) -> str:
    f = sample_factor(m, iv, band)
    more = ("no sample decides it: the value sits on the band's edge" if not math.isfinite(f)
            else f"about {f:.2g} times the present sample (replicas or networks) would "
                 "decide it")
    return (f"measured {m:.4g}, 95% interval [{iv[0]:.4g}, {iv[1]:.4g}] straddles the band "
            f"[{band[0]:.4g}, {band[1]:.4g}]: {more}")


def human_reason(m: float, p: float, tol: Tolerance, iv: tuple[float, float],
                 band: tuple[float, float]) -> str:
    """Why a measurement disagrees, in words: its interval against the band."""
    where = (f"95% interval [{iv[0]:.4g}, {iv[1]:.4g}]" if iv[1] > iv[0] else
             "no uncertainty: an exact value")
    lo, hi = band
    text = (f"[{lo:.4g}, {hi:.4g}]" if math.isfinite(lo) and math.isfinite(hi) else
            f"<= {hi:.4g}" if math.isfinite(hi) else f">= {lo:.4g}")
    if tol.kind == "log" and m > 0 and p > 0:
        return (f"measured {m:.4g}, paper {p:.4g}: a factor {max(m / p, p / m):.3g} apart, "
                f"outside the band {text} ({where})")
    return f"measured {m:.4g}, paper {p:.4g}: outside the band {text} ({where})"


@dataclass(frozen=True)
class Select:
    """A selector into the products' table of readings (:mod:`springflow.products.tables`):
    the rows of ``product`` (default: the claim's) with this ``observable``, ``statistic``
    (None: any; a trailing ``*``: any with that prefix), ``network`` (a spec: its
    canonical name; None: any) and case keys (``gamma`` matched to
    :data:`GAMMA_RTOL`, others exactly; ``below``: strictly below). ``setup``
    ``"sensitivity"`` marks the selected readings as such whatever their row says (rows
    of other networks than the claim's, say)."""

    observable: str
    statistic: str | None = None
    network: dict | None = None
    product: str | None = None
    case: tuple = ()
    below: tuple = ()
    setup: str | None = None

    def matches(self, r: dict, product: str) -> bool:
        """Whether table row ``r`` is selected (``product``: the claim's)."""
        if r.get("product") != (self.product or product) or r["observable"] != self.observable:
            return False
        st = self.statistic
        if st is not None and not (r["statistic"].startswith(st[:-1]) if st.endswith("*")
                                   else r["statistic"] == st):
            return False
        if self.network is not None and r["network"] != network_name(self.network):
            return False
        case = r.get("case") or {}
        for k, v in self.case:
            have = case.get(k)
            if have is None or not (same_gamma(have, v) if _number(v) else have == v):
                return False
        return all(case.get(k) is not None and case[k] < v and not same_gamma(case[k], v)
                   for k, v in self.below)

    def describe(self) -> dict:
        """The selector as data (the report's JSON)."""
        return {k: v for k, v in (("product", self.product), ("observable", self.observable),
                                  ("statistic", self.statistic),
                                  ("network", None if self.network is None
                                   else network_name(self.network)),
                                  ("case", dict(self.case) or None),
                                  ("below", dict(self.below) or None),
                                  ("setup", self.setup)) if v is not None}


def select(observable: str, statistic: str | None = None, *, network: dict | None = None,
           product: str | None = None, setup: str | None = None, below: dict | None = None,
           **case) -> Select:
    """A :class:`Select`, its case keys as keyword arguments (``gamma=0.13``)."""
    return Select(observable, statistic, network, product, tuple(sorted(case.items())),
                  tuple(sorted((below or {}).items())), setup)


def _number(v) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


def network_name(spec: dict) -> str:
    """The canonical name of a network spec (``regular_p7_q0``)."""
    from ..networks import canonical_name

    return canonical_name(spec)


@dataclass(frozen=True)
class Claim:
    """One quantitative claim of the paper, as one declarative record.

    ``primary`` selects the row of the products' table of readings the claim is judged on
    (a tuple: the first selector that finds a row, for products made before a reading
    existed), ``readings`` the further rows shown beside it; each compared with
    ``paper_value`` and ``tolerance`` unless its row carries its own reference. No
    measuring code: the numbers are the products' (:mod:`springflow.products.tables`).
    """

    id: str
    section: str
    claim: str
    paper_value: float
    unit: str
    """The unit of the paper value and the measurement (l0, tau0 = sqrt(m/k0), v0)."""
    tolerance: Tolerance
    product: str
    primary: Select | tuple[Select, ...]
    note: str = ""
    readings: tuple[Select, ...] = ()
    """More readings of the claim beside the primary one: other definitions of the
    quantity, or the same measurement against another prediction (e.g. the equipartition
    value for the run's protocol)."""
    not_comparable: str = ""
    """Why the paper's value cannot be compared with any measurement (verdict
    ``not comparable``); its readings still compare what can be."""
    kind: str = "physics"
    """``identity`` for a claim that holds by construction (V = 10T + 2, f = 0);
    ``convergence`` for a value a stop criterion or tolerance of the workflow fixes;
    ``bound`` for one a theorem guarantees; ``physics`` otherwise."""
    identity_when: Select | None = None
    """A row whose nonzero value makes the claim an ``identity`` (the curvature of a
    network that relaxed stress-free, fixed by its equilateral triangles)."""
    quote: str = ""
    """The paper's sentence, verbatim (filled by the verdicts work)."""
    statistic: str = ""
    """The statistic and sample the paper used."""
    depends_on: tuple[str, ...] = ()
    """Ids of the claims whose measurements this one reuses (not independent)."""
    exact: str = ""
    """Why the primary carries no uncertainty where it is not a statistic (one relaxed
    shape, a bound over runs); the report states it beside the measurement."""
    words: str = ""
    """The words of the quote the band comes from (:mod:`springflow.report.bands`)."""
    theorem: str = ""
    """For a ``bound`` claim: the theorem that guarantees it, in one line."""
    previous: str = ""
    """Where the primary reading changed: the start of the definition of the reading that
    was the primary before (the report lists the claims whose verdict that changed)."""

    @property
    def primaries(self) -> tuple[Select, ...]:
        return self.primary if isinstance(self.primary, tuple) else (self.primary,)

    @property
    def network_name(self) -> str | None:
        """The canonical name of the network the primary selects (None: several)."""
        net = self.primaries[0].network
        return None if net is None else network_name(net)


KINDS = ("physics", "identity", "convergence", "bound")
"""The kinds of claim, counted apart: ``physics`` (a measurement that could disagree),
``identity`` (holds by construction), ``convergence`` (a value a stop criterion or
tolerance of the workflow fixes), ``bound`` (a theorem guarantees it for any network: its
agreement tests the code, not the paper's physics; :attr:`Claim.theorem` says which)."""


def _words(text: str) -> str:
    return " ".join(str(text).split())


def quote_in(quote: str, texts) -> bool:
    """Whether ``quote`` stands verbatim in one of ``texts`` (the paper's .tex sources),
    line breaks and runs of spaces read as one space."""
    q = _words(quote)
    return bool(q) and any(q in _words(t) for t in texts)


GAMMA_RTOL = 1e-9
"""Two disturbance strengths this close (relative) are one case."""


def same_gamma(a: float, b: float) -> bool:
    """Whether two Gamma values name the same case (the one rule of the report)."""
    return math.isclose(float(a), float(b), rel_tol=GAMMA_RTOL, abs_tol=1e-15)


def paper(product: str, *keys: str) -> float:
    """The paper's value as its product states it (``paper[key][...]`` of
    :data:`springflow.products.PRODUCTS`), so each paper value is written once."""
    from ..products import PRODUCTS

    value = PRODUCTS[product].paper
    for k in keys:
        value = value[k]
    return float(value)


@dataclass(frozen=True)
class Reading:
    """One reading of a claim: a precise definition, its measurement and the value it is
    judged against (``reference``: the paper's value or a prediction for that reading)."""

    definition: str
    measured: float | None
    uncertainty: float | None
    reference: float
    tolerance: Tolerance
    unit: str = ""
    reference_is: str = "paper"
    lower_bound: bool = False
    """The measurement bounds the quantity from below (censored at a window)."""
    setup: str = "sensitivity"
    """``paper`` when the reading is the paper's setup (network, Gamma, statistic and
    protocol as the paper states them), else ``sensitivity``: only paper-setup readings can
    say under which reading a disagreement reproduces."""
    interval: tuple[float, float] | None = None
    """Its own 95% interval, where it is not the value +- 2 uncertainties."""
