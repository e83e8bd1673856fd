"""The paper's words -> the band a claim is judged against: one table, with the reasoning.

A claim names the words of its quote that state how close a measurement must be (its
``words``); its tolerance comes from here, so the same words give the same band in every
claim. A verdict is an equivalence test on the band (:func:`springflow.report.base.verdict`):
the band is what the words allow, never widened by the measurement's uncertainty.
"""

from __future__ import annotations

from dataclasses import dataclass

from .base import Tolerance


@dataclass(frozen=True)
class Band:
    """What one phrase of the paper allows.

    Attributes
    ----------
    tolerance : the band (its kind and value; :meth:`Tolerance.band` around the paper's
        value)
    reasoning : why these words allow that much, in one or two sentences
    """

    tolerance: Tolerance
    reasoning: str


BANDS: dict[str, Band] = {
    "exact": Band(Tolerance("abs", 0.0),
                  "a count or a construction (V = 10T + 2, f = 0): nothing but the value"),
    "all": Band(Tolerance("abs", 0.0),
                "a universal statement over the sample: one counterexample refutes it, and "
                "it holds while none is found (judged on the count, no interval)"),
    "as small as": Band(Tolerance("max", None),
                        "one-sided, and the paper states an order (10^-10, about 10^-6, "
                        "1.6e-3 %), not a digit: at most ten times the value"),
    "very close to": Band(Tolerance("rel", 1e-3),
                          "a geometric value stated as the exact one it approaches (pi/3): "
                          "within 0.1 %"),
    "about": Band(Tolerance("rel", 0.3),
                  "a value with one significant figure, or read off a figure (10 %, 1500, "
                  "300): within 30 %, the half-width of its last digit's range"),
    "= (two figures)": Band(Tolerance("rel", 0.1),
                            "a value given to two significant figures (omega_g = 0.86; 4 % "
                            "beside 4.8 %, both at the finer one's precision): within 10 %"),
    "= (four figures)": Band(Tolerance("rel", 0.05),
                             "a value given to four figures but read from a histogram's peak "
                             "(v_p = 15.99): within 5 %"),
    "+-": Band(Tolerance("abs", None), "the paper's own plus-minus (1.4 +- 0.1): that band"),
    "larger by": Band(Tolerance("abs", 0.1),
                      "'larger by 20 %': within half the stated excess (1.2 +- 0.1), a band "
                      "that excludes both 1.0 and 1.05"),
    "larger than": Band(Tolerance("min", 0.0), "one-sided: at least the value"),
    "insensitive": Band(Tolerance("abs", 0.25),
                        "a ratio across conditions that vary over decades (Gamma), a factor "
                        "of about 3 (V) or regular against amorphous ('insensitive', "
                        "'almost invariant', 'independent', 'almost unaffected'): within a "
                        "quarter, about 0.1 decade on the paper's logarithmic axes"),
    "approaches unity": Band(Tolerance("abs", 0.01),
                             "a limit the curves of Fig. 4 reach: within 1 %"),
    "at the order": Band(Tolerance("log", 1.0), "'at the order 10^-8': within a factor 10"),
    "in about one": Band(Tolerance("log", 0.3),
                         "'in about one characteristic time', 'rapidly': within a factor 2"),
}
"""Every phrase a claim's band comes from, with its reasoning."""

SYNONYMS = {"almost invariant": "insensitive", "independent": "insensitive",
            "almost unaffected": "insensitive", "rapidly": "in about one",
            "much larger": "larger than", "as large as": "about", "in the range of": "+-",
            "read off a figure": "about"}
"""Other words of the paper that mean one of :data:`BANDS`' phrases."""


def band(words: str, paper_value: float | None = None, value: float | None = None
         ) -> Tolerance:
    """The tolerance ``words`` give (a :data:`BANDS` phrase or a :data:`SYNONYMS` word).
    ``value``: the number the phrase carries where the band is the paper's own ('+-' its
    half-width; 'as small as' the value itself, the band reaching ten times it)."""
    key = SYNONYMS.get(words, words)
    if key not in BANDS:
        raise KeyError(f"no band for the words {words!r}; add them to report.bands.BANDS "
                       "with the reasoning")
    tol = BANDS[key].tolerance
    if key == "as small as":
        return Tolerance("max", 9.0 * float(paper_value if value is None else value))
    if tol.value is None:
        return Tolerance(tol.kind, float(value))
    return tol


def reasoning(words: str) -> str:
    """Why ``words`` allow the band they give."""
    return BANDS[SYNONYMS.get(words, words)].reasoning
