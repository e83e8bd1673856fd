"""The reproduction report's summary figure: every claim's measurement against the paper's
band, on one axis where each band spans [-1, 1]."""

from __future__ import annotations

import math

VERDICT_COLOURS = {"agrees": "#1b7837", "disagrees": "#c51b7d", "inconclusive": "#e08214",
                   "not measured": "#999999", "not comparable": "#999999"}
"""One colour per verdict (the report's table cells use the same three hues, lighter)."""
CLIP = 4.0
"""Positions beyond +-CLIP band half-widths are drawn at the edge, with an arrow."""


def band_position(x: float, band: list, kind: str, paper: float) -> float | None:
    """Where ``x`` lies relative to the claim's band: -1 and +1 at its edges, 0 at its
    centre (for a log band, in log space); a one-sided band's open side is scaled by its
    closed edge's distance from the paper's value (or |paper|, or 1, where that is zero).

    Parameters
    ----------
    x : float
        A measured value or an end of its interval, in the claim's unit.
    band : [low, high]
        The band (None for an open side), in the claim's unit.
    kind : str
        The band's kind (``abs``, ``rel``, ``log``, ``min``, ``max``).
    paper : float
        The paper's value.
    """
    lo, hi = band
    if x is None or not math.isfinite(x):
        return None
    if kind == "log":
        if x <= 0 or lo is None or hi is None or lo <= 0:
            return None
        x, lo, hi = math.log10(x), math.log10(lo), math.log10(hi)
    if lo is not None and hi is not None:
        half = (hi - lo) / 2
        if half == 0:  # an exact band: on it, or beyond the axis on its side
            return 0.0 if x == lo else math.copysign(2 * CLIP, x - lo)
        return (x - (lo + hi) / 2) / half
    edge = lo if lo is not None else hi
    scale = abs(edge - paper) or abs(paper) or 1.0
    z = (x - edge) / scale
    return z - 1 if lo is not None else 1 + z  # the open side beyond -1 or +1


def plot_claims(rep: dict):
    """One row per claim: its band shaded on [-1, 1], its 95% interval as a bar and its
    measurement as a marker coloured by verdict (open for a lower bound); claims without a
    measurement are listed at the bottom without a marker."""
    import matplotlib.pyplot as plt

    from . import STYLE, caption

    claims = [c for c in rep["claims"] if c.get("verdict") != "not comparable"]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(7.0, 0.24 * len(claims) + 1.2))
        ax.axvspan(-1, 1, color="0.9", zorder=0)
        for i, c in enumerate(claims):
            y = len(claims) - 1 - i
            kind, band = c["tolerance"]["kind"], c["band"]
            m = band_position(c["measured_value"], band, kind, c["paper_value"])
            if m is None:
                ax.text(0, y, c["verdict"], ha="center", va="center", fontsize=7,
                        color=VERDICT_COLOURS["not measured"])
                continue
            iv = c.get("interval") or [c["measured_value"]] * 2
            a, b = (band_position(v, band, kind, c["paper_value"]) for v in iv)
            a, b = (m if v is None else max(-CLIP, min(CLIP, v)) for v in (a, b))
            colour = VERDICT_COLOURS[c["verdict"]]
            ax.plot([a, b], [y, y], color=colour, lw=2, solid_capstyle="butt")
            clipped = max(-CLIP, min(CLIP, m))
            ax.plot([clipped], [y], marker=">" if m > CLIP else "<" if m < -CLIP else "o",
                    ms=5, color=colour,
                    mfc="white" if c.get("lower_bound") else colour)
        ax.set_yticks(range(len(claims)))
        ax.set_yticklabels([c["id"] for c in reversed(claims)], fontsize=7)
        ax.set_ylim(-0.7, len(claims) - 0.3)
        ax.set_xlim(-CLIP - 0.4, CLIP + 0.4)
        ax.set_xlabel("position relative to the paper's band (band edges at -1 and +1)")
        for v in ("agrees", "disagrees", "inconclusive"):
            ax.plot([], [], "o", color=VERDICT_COLOURS[v], label=v)
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.6 / (0.24 * len(claims) + 1)),
                  ncol=3, frameon=False, fontsize=7)
        caption(ax, "Each claim's measurement (marker; open: a lower bound) and its 95% "
                    "interval (bar) against the band the paper's words allow (grey, from -1 "
                    "to +1 band half-widths; a log band in log space; a one-sided band's open "
                    "side scaled by its edge's distance from the paper's value); markers at "
                    f"the edge with an arrow lie beyond {CLIP:g}; colour: the verdict. A claim "
                    "without a measurement has no marker.")
        fig.tight_layout()
    return fig
