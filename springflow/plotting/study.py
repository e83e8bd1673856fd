"""The stress-free study: fraction of amorphous networks that relax stress-free."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..defaults import STRESS_FREE_STRAIN
from . import STYLE


def plot_stress_free_study(rows: list[dict], by_V: list[dict], by_n7: list[dict]):
    """Three panels: fraction stress-free vs V, vs number of seven-fold vertices, and the
    residual strain of every network against its seven-fold count."""
    plt.rcParams.update(STYLE)
    fig, axes = plt.subplots(1, 3, figsize=(10, 3.2), constrained_layout=True)
    for ax, groups, key, xlabel in ((axes[0], by_V, "V", "number of particles V"),
                                    (axes[1], by_n7, "n7", "number of seven-fold vertices")):
        xs = np.array([g[key] for g in groups], float)
        f = np.array([g["fraction"] for g in groups])
        err = np.array([[g["fraction"] - g["ci95_low"] for g in groups],
                        [g["ci95_high"] - g["fraction"] for g in groups]])
        ax.errorbar(xs, f, yerr=err, fmt="o-", capsize=3, label="stress-free fraction (95% CI)")
        for g in groups:
            ax.annotate(f"{g['stress_free']}/{g['networks']}", (g[key], g["fraction"]),
                        textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.set(xlabel=xlabel, ylabel="fraction stress-free", ylim=(-0.05, 1.1))
        ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), frameon=False)
    ax = axes[2]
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
    return fig
