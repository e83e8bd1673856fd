"""The stress-free study: fraction of amorphous networks that relax stress-free."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..defaults import FOLDED_RG_OVER_R, STRESS_FREE_STRAIN
from . import STYLE, caption

LABEL_ROW0, LABEL_ROW = 1.04, 0.055
"""Where (d)'s count labels sit (fraction units): one row per method from LABEL_ROW0 up,
so that methods at one V never overlap, whatever their intervals."""


def plot_stress_free_study(rows: list[dict], by_V: list[dict], by_n7: list[dict],
                           methods: list[dict] = ()):
    """Four panels: fraction stress-free vs V, vs number of seven-fold vertices, the
    residual strain of every network against its seven-fold count, and each method's
    success rate against V (95% Wilson intervals, CPU seconds annotated)."""
    plt.rcParams.update(STYLE)
    fig, axes = plt.subplots(1, 4, figsize=(15.5, 3.3), constrained_layout=True,
                             gridspec_kw={"width_ratios": [1, 1, 1.15, 1.7]})
    for ax, groups, key, xlabel in ((axes[0], by_V, "V", "number of particles V"),
                                    (axes[1], by_n7, "n7",
                                     "number of seven-fold vertices (bins)")):
        _fraction_panel(ax, groups, key, xlabel)
    _strain_panel(fig, axes[2], rows)
    _methods_panel(axes[3], methods)
    return fig


def _fraction_panel(ax, groups, key, xlabel) -> None:
    """The fraction stress-free after the multi-start search against ``key`` (V or the
    seven-fold count, binned), with 95% Wilson intervals."""
    xs = np.array([g[key] for g in groups], float)
    f = np.array([g["fraction"] for g in groups])
    err = np.array([[g["fraction"] - g["ci95_low"] for g in groups],
                    [g["ci95_high"] - g["fraction"] for g in groups]])
    bins = [g.get(f"{key}_range") for g in groups]
    xerr = None if key == "V" or None in bins else np.array(
        [[x - r[0] for x, r in zip(xs, bins, strict=True)],
         [(r[1] if r[1] is not None else x) - x for x, r in zip(xs, bins, strict=True)]])
    ax.errorbar(xs, f, yerr=err, xerr=xerr, fmt="o-", capsize=3,
                label="after multi-start\n(method multistart in d)")
    for g in groups:
        ax.annotate(f"{g['stress_free']}/{g['networks']}", (g[key], g["fraction"]),
                    textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set(xlabel=xlabel, ylabel="fraction stress-free", ylim=(-0.05, 1.1))
    ax.legend(loc="upper right", fontsize=7)
    caption(ax, f"Fraction of the amorphous networks that relax stress-free (max strain ≤ "
                f"{STRESS_FREE_STRAIN:g}) after the multi-start search, against {xlabel}, "
                "with 95% Wilson intervals; labels: stress-free/networks."
                + (" The networks are binned by their seven-fold count: each point "
                   "stands at its bin's mean count, its horizontal bar spanning the bin."
                   if key == "n7" else ""))


def _strain_panel(fig, ax, rows) -> None:
    """Every network's residual max strain against its seven-fold count, after the
    multi-start search and by direct minimization."""
    n7 = np.array([r["n7"] for r in rows])
    s = np.array([max(r["max_strain"], 1e-16) for r in rows])
    sd = np.array([max(r["direct_max_strain"], 1e-16) for r in rows])
    V = np.array([r["V"] for r in rows])
    sc = ax.scatter(n7, s, c=V, cmap="plasma", s=18, label="after multi-start")
    ax.scatter(n7, sd, facecolors="none", edgecolors="0.5", s=18, label="direct minimization")
    ax.axhline(STRESS_FREE_STRAIN, color="k", ls="--", lw=0.8, label="stress-free threshold")
    ax.set(yscale="log", xlabel="number of seven-fold vertices",
           ylabel=r"max$|\ell-\ell_0|/\ell_0$")
    fig.colorbar(sc, ax=ax, label="V")
    ax.legend(loc="center right", fontsize=7)
    caption(ax, "Residual max strain max|ℓ − ℓ0|/ℓ0 of every network against its number of "
                "seven-fold vertices: after the multi-start search (filled, colour V) and by "
                "direct minimization of the built network (open grey); dashed: the "
                "stress-free threshold.")


def _methods_panel(ax, methods) -> None:
    """Each stress-free method's success rate against V, CPU seconds in the legend."""
    names = list(dict.fromkeys(m["method"] for m in methods))
    sizes = sorted({m["V"] for m in methods})
    step = 0.8 / max(len(names), 1)
    for k, name in enumerate(names):
        sel = sorted((m for m in methods if m["method"] == name and m["tried"]),
                     key=lambda m: m["V"])
        if not sel:
            continue
        x = np.array([sizes.index(m["V"]) for m in sel], float) + step * (k - len(names) / 2)
        f = np.array([m["fraction"] for m in sel])
        err = np.array([[m["fraction"] - m["low"] for m in sel],
                        [m["high"] - m["fraction"] for m in sel]])
        cpu = sum(m["cpu_seconds"] for m in sel)
        ax.errorbar(x, f, yerr=err, fmt="os^Dv"[k % 5], ms=4, capsize=2, ls="none",
                    color=f"C{k}", label=f"{name} ({cpu:.0f} CPU-s)")
        for xi, m in zip(x, sel, strict=True):  # one row of labels per method
            ax.text(xi, LABEL_ROW0 + LABEL_ROW * k, f"{m['stress_free']}/{m['tried']}",
                    ha="center", va="bottom", fontsize=5, color=f"C{k}")
            if m.get("folded"):  # open marker: the stress-free ones that are not folded
                ax.plot([xi], [m["stress_free_spherical"] / m["tried"]], "os^Dv"[k % 5],
                        mfc="none", color=f"C{k}", ms=6)
    ax.set_xticks(range(len(sizes)))
    ax.set_xticklabels([str(v) for v in sizes])
    top = max(1.35, LABEL_ROW0 + LABEL_ROW * len(names) + 0.02)
    ax.set(xlabel="number of particles V", ylabel="fraction stress-free", ylim=(-0.05, top),
           title="by method (95% Wilson)")
    ax.plot([], [], "o", mfc="none", color="0.4", label="open: unfolded stress-free only")
    ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    caption(ax, "Each stress-free method's success rate against V (95% Wilson intervals; "
                "labels: stress-free/tried, one row per method above the bars; CPU seconds in the "
                "legend). Open markers: the "
                f"rate counting only unfolded stress-free states (R_g/R ≥ {FOLDED_RG_OVER_R:g}, "
                "R_g of the relaxed state over that of the built network on its sphere; a "
                "folded state "
                "is stress-free but not a sphere-like polyhedron). Direct: one descent from "
                "the built network, which is why it can differ from (a), which is "
                "multi-start.")
