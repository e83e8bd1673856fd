"""What a claim is: its record, its readings, its tolerance and the verdict rule.

A claim is one record (:class:`Claim`): the paper's words and section, the paper's value,
its unit and tolerance, its kind, the claims it depends on, the product and the network it
reads, how its primary reading is measured and its further readings. The claims
themselves are data in :mod:`.claims`, one module per section of the paper.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

VERDICTS = ("agrees", "disagrees", "not measured", "not comparable")


@dataclass(frozen=True)
class Tolerance:
    """How close a measurement must be to the paper's value to agree.

    kind: "abs" (|m - p| <= value + 2 u), "rel" (|m - p| <= value |p| + 2 u),
    "log" (|log10(m/p)| <= value), "max" (m <= p + value: the paper gives a bound),
    "min" (m >= p - value: the paper says the quantity is larger than p).
    """

    kind: str
    value: float

    def describe(self) -> str:
        return {"abs": f"|measured - paper| <= {self.value:g} + 2 uncertainty",
                "rel": f"|measured - paper| <= {self.value:g} x |paper| + 2 uncertainty",
                "log": f"|log10(measured / paper)| <= {self.value:g}",
                "max": f"measured <= paper + {self.value:g}",
                "min": f"measured >= paper - {self.value:g}"}[self.kind]


def verdict(measured: float | None, paper: float, tol: Tolerance,
            uncertainty: float | None = None) -> tuple[str, str]:
    """(verdict, reason): 'agrees', 'disagrees' or 'not measured'."""
    if measured is None or (isinstance(measured, float) and not math.isfinite(measured)):
        return "not measured", "the workflow's products hold no finite value for it"
    u = 0.0 if uncertainty is None or not math.isfinite(uncertainty) else float(uncertainty)
    m, p = float(measured), float(paper)
    if tol.kind == "abs":
        ok, dev = abs(m - p) <= tol.value + 2 * u, abs(m - p)
    elif tol.kind == "rel":
        ok, dev = abs(m - p) <= tol.value * abs(p) + 2 * u, abs(m - p) / abs(p)
    elif tol.kind == "log":
        ok = m > 0 and p > 0 and abs(math.log10(m / p)) <= tol.value
        dev = abs(math.log10(m / p)) if m > 0 and p > 0 else float("inf")
    elif tol.kind == "max":
        ok, dev = m <= p + tol.value, m - p
    elif tol.kind == "min":
        ok, dev = m >= p - tol.value, p - m
    else:
        raise ValueError(f"unknown tolerance kind {tol.kind!r}")
    if ok:
        return "agrees", ""
    return "disagrees", human_reason(m, p, tol, u, dev)


def human_reason(m: float, p: float, tol: Tolerance, u: float, dev: float) -> str:
    """Why a measurement disagrees, in words: by how much, against what allowance."""
    unc = f" and twice its uncertainty {u:.2g}" if u > 0 else " (no uncertainty estimated)"
    if tol.kind == "abs":
        allowed = f"the tolerance {tol.value:.3g}{unc}" if tol.value > 0 else \
            f"an exact match{unc}" if u > 0 else "an exact match"
        return f"measured {m:.4g}, paper {p:.4g}: off by {dev:.3g}, more than {allowed}"
    if tol.kind == "rel":
        return (f"measured {m:.4g}, paper {p:.4g}: off by {100 * dev:.3g}%, more than "
                f"{100 * tol.value:.3g}%{unc}")
    if tol.kind == "log":
        return (f"measured {m:.4g}, paper {p:.4g}: a factor {10 ** dev:.3g} apart, more "
                f"than the factor {10 ** tol.value:.3g} allowed")
    if tol.kind == "min":
        return (f"measured {m:.4g} is below the paper's {p:.4g}"
                + (f" by more than {tol.value:.3g}" if tol.value else ""))
    return (f"measured {m:.4g} is above the paper's bound {p:.4g}"
            + (f" by more than {tol.value:.3g}" if tol.value else ""))


Measure = Callable[["dict", "Claim"], tuple[float | None, float | None, str]]


@dataclass(frozen=True)
class Claim:
    """One quantitative claim of the paper, as one record.

    ``measure(products, claim)`` gives the primary reading (measured, uncertainty, how)
    against ``paper_value``; ``readings(products, claim)`` the further readings. Both read
    the claim's own fields (``network``, ``params``, ``paper_value``), so each fact is
    stated once, here.
    """

    id: str
    section: str
    claim: str
    paper_value: float
    unit: str
    """The unit of the paper value and the measurement (l0, tau0 = sqrt(m/k0), v0)."""
    tolerance: Tolerance
    product: str
    measure: Measure
    note: str = ""
    readings: Callable[[dict, Claim], list[Reading]] | None = None
    """More readings of the claim beside the primary one (``measure`` against
    ``paper_value``): other definitions of the quantity, or the same measurement against
    another prediction (e.g. the equipartition value for the run's protocol)."""
    not_comparable: str = ""
    """Why the paper's value cannot be compared with any measurement (verdict
    ``not comparable``); its readings still compare what can be."""
    kind: str | Callable[[dict, Claim], str] = "physics"
    """``identity`` for a claim that holds by construction (V = 10T + 2, f = 0, the
    curvature of a stress-free network); ``convergence`` for a value a stop criterion or
    tolerance of the workflow fixes; ``physics`` otherwise; or a function of the products
    that decides."""
    network: dict | None = None
    """The spec of the network the claim is about (its name: :attr:`network_name`)."""
    params: dict = field(default_factory=dict)
    """The claim's own parameters (e.g. ``gamma``), read by its measure and readings."""
    quote: str = ""
    """The paper's sentence, verbatim (filled by the verdicts work)."""
    statistic: str = ""
    """The statistic and sample the paper used."""
    depends_on: tuple[str, ...] = ()
    """Ids of the claims whose measurements this one reuses (not independent)."""
    exact: str = ""
    """Why the primary carries no uncertainty where it is not a statistic (one relaxed
    shape, a bound over runs); the report states it beside the measurement."""
    previous: str = ""
    """Where the primary reading changed: the start of the definition of the reading that
    was the primary before (the report lists the claims whose verdict that changed)."""

    @property
    def network_name(self) -> str | None:
        """The canonical name of :attr:`network` (``regular_p7_q0``)."""
        from ..networks import canonical_name

        return None if self.network is None else canonical_name(self.network)


KINDS = ("physics", "identity", "convergence")
"""The kinds of claim, counted apart: ``physics`` (a measurement that could disagree),
``identity`` (holds by construction), ``convergence`` (a value a stop criterion or
tolerance of the workflow fixes)."""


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
    """The paper's value as its product module states it (``PAPER[key][...]`` of
    :data:`springflow.products.PRODUCTS`), so each paper value is written once."""
    from ..products import PRODUCTS

    value = PRODUCTS[product].PAPER
    for k in keys:
        value = value[k]
    return float(value)


def get(products: dict, name: str) -> dict:
    """A product's JSON; KeyError (the claim is not measured) when it is absent."""
    if name not in products:
        raise KeyError(name)
    return products[name]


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
