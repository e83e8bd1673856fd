"""E_K/E_P against time, and the late-time bond-strain law."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from . import STYLE, network_title, readable_log_axis


def _label(net: dict, V: int) -> str:
    return network_title(net, V)


def plot_energy_ratio(series, cases, strain, late_time: float):
    """Panels: one E_K/E_P(t) panel per network (replica mean; late window shaded; the
    references 1, V/(V-2) and the soft-mode prediction), then <dl^2>/l0^2 against Gamma."""
    plt.rcParams.update(STYLE)
    names = list(dict.fromkeys(run["network"]["name"] for run, *_ in series))
    fig, axes = plt.subplots(1, len(names) + 1, figsize=(3.6 * (len(names) + 1), 3.3),
                             constrained_layout=True)
    colours = plt.get_cmap("viridis")
    gammas = sorted({c["gamma"] for c in cases})
    for ax, name in zip(axes, names, strict=False):
        for run, t, ek, ep in series:
            if run["network"]["name"] != name:
                continue
            g = run["disturbance"]["gamma"]
            col = colours(gammas.index(g) / max(1, len(gammas) - 1) * 0.85)
            ratio = ek.mean(axis=1) / ep.mean(axis=1)
            ok = t > 0
            ax.plot(t[ok], ratio[ok], color=col, lw=0.5, label=rf"$\Gamma$ = {g:g}")
        case = next(c for c in cases if c["name"] == name)
        V = case["V"]
        ax.axhline(1.0, color="r", lw=0.8, label="1")
        ax.axhline(V / (V - 2), color="k", ls="--", lw=0.8, label="V/(V-2)")
        for k, (thr, pred) in enumerate(case["predicted_ratio_soft_modes"].items()):
            if abs(pred - V / (V - 2)) > 1e-12:
                ax.axhline(pred, color="0.4", ls=":", lw=0.9 + 0.3 * k,
                           label=f"soft modes (ω² < {thr}) quartic")
        ax.axvspan(late_time, t[-1], color="0.9", zorder=0)
        own = [c for c in cases if c["name"] == name]
        for j, c in enumerate(own):
            ax.errorbar(t[-1] * 1.15, c["late_ratio"], yerr=c["late_ratio_err"], fmt="o",
                        ms=3, capsize=2, clip_on=False,
                        label="late mean (shaded window)" if j == 0 else None,
                        color=colours(gammas.index(c["gamma"]) / max(1, len(gammas) - 1)
                                      * 0.85))
        ax.set(xscale="log", xlabel=r"time $t$ ($\tau_0$)", ylabel=r"$E_K/E_P$",
               title=_label(case["network"], V), ylim=(0.8, 1.3))
        ax.legend(fontsize=6, loc="lower right", ncol=2, framealpha=0.9)
    ax = axes[-1]
    snames = list(dict.fromkeys(s["name"] for s in strain))
    for k, name in enumerate(snames):
        rows = sorted((s for s in strain if s["name"] == name), key=lambda s: s["gamma"])
        g = np.array([s["gamma"] for s in rows])
        y = np.array([s["mean_sq_strain"] for s in rows])
        err = np.array([s["mean_sq_strain_err"] or 0.0 for s in rows])
        mk = "os^D"[k % 4]
        ax.errorbar(g, y, yerr=err, fmt=mk, ms=4, capsize=2,
                    label=_label(rows[0]["network"], rows[0]["V"]))
        pred = np.array([s["predicted"] for s in rows])
        ax.plot(g, pred, "-", lw=0.8, color=f"C{k}", label=f"(V/2E) Γ², V = {rows[0]['V']}")
    ax.set(xscale="log", yscale="log", xlabel=r"disturbance $\Gamma$ ($v_0 = \ell_0/\tau_0$)",
           ylabel=r"late-time $\langle\Delta\ell^2\rangle/\ell_0^2$",
           title="bond-strain law")
    readable_log_axis(ax.xaxis)
    readable_log_axis(ax.yaxis)
    ax.legend(fontsize=6.5)
    return fig
