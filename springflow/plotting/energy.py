"""E_K/E_P against time, and the late-time bond-strain law."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from . import STYLE, network_title, readable_log_axis


def _label(net: dict, V: int) -> str:
    return network_title(net, V)


def _short(name: str, rows: list[dict]) -> str:
    r = next(x for x in rows if x["name"] == name)
    sf = "stress-free" if r.get("stress_free") else f"strained {100 * r['max_strain']:.2g}%"
    return f"{name} ({sf})"


def plot_energy_ratio(series, cases, strain, late_time: float, gamma_scan=(),
                      window_scan=()):
    """Top row: one E_K/E_P(t) panel per network (replica mean, E_P above the relaxed
    minimum; late window shaded; the references 1, V/(V-2), (V+2)/(V-2) and the soft-mode
    prediction). Bottom row: <dl^2>/l0^2 against Gamma; the late ratio against Gamma per
    network and protocol with the rigid-body and crossover predictions; the late ratio
    against the averaging window."""
    plt.rcParams.update(STYLE)
    names = list(dict.fromkeys(run["network"]["name"] for run, *_ in series))
    ncol = max(len(names), 3)
    fig, grid = plt.subplots(2, ncol, figsize=(3.6 * ncol, 6.8), constrained_layout=True,
                             squeeze=False)
    axes = list(grid[0][:len(names)]) + list(grid[1][:3])
    for ax in list(grid[0][len(names):]) + list(grid[1][3:]):
        ax.set_visible(False)
    colours = plt.get_cmap("viridis")
    gammas = sorted({c["gamma"] for c in cases})
    for ax, name in zip(axes, names, strict=False):
        for run, t, ek, ep in series:
            if run["network"]["name"] != name:
                continue
            g = run["disturbance"]["gamma"]
            col = colours(gammas.index(g) / max(1, len(gammas) - 1) * 0.85)
            above = (ep - run["minimum_energy"]).mean(axis=1)
            ok = (t > 0) & (above > 0)
            ratio = np.divide(ek.mean(axis=1), above, out=np.full_like(above, np.nan),
                              where=above > 0)
            ax.plot(t[ok], ratio[ok], color=col, lw=0.5, label=rf"$\Gamma$ = {g:g}")
        case = next(c for c in cases if c["name"] == name)
        V = case["V"]
        ax.axhline(1.0, color="r", lw=0.8, label="1")
        ax.axhline(V / (V - 2), color="k", ls="--", lw=0.8, label="V/(V-2) (paper)")
        ax.axhline((V + 2) / (V - 2), color="C1", ls="-.", lw=0.8,
                   label="(V+2)/(V-2) (no removal)")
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
        sf = "stress-free" if case["stress_free"] else \
            f"strained, max strain {100 * case['max_strain']:.2g}%"
        ax.set(xscale="log", xlabel=r"time $t$ ($\tau_0$)",
               ylabel=r"$E_K/(E_P - E_{\min})$",
               title=f"{_label(case['network'], V)}\n{sf}", ylim=(0.8, 1.3))
        ax.legend(fontsize=6, loc="lower right", ncol=2, framealpha=0.9)
    ax = axes[len(names)]
    snames = list(dict.fromkeys(s["name"] for s in strain))
    for k, name in enumerate(snames):
        rows = sorted((s for s in strain if s["name"] == name), key=lambda s: s["gamma"])
        g = np.array([s["gamma"] for s in rows])
        y = np.array([s["mean_sq_strain"] for s in rows])
        err = np.array([s["mean_sq_strain_err"] or 0.0 for s in rows])
        mk = "os^D"[k % 4]
        sf = "stress-free" if rows[0].get("stress_free") else "strained"
        ax.errorbar(g, y, yerr=err, fmt=mk, ms=4, capsize=2,
                    label=f"{_label(rows[0]['network'], rows[0]['V'])}, {sf}")
        pred = np.array([s["predicted"] for s in rows])
        ax.plot(g, pred, "-", lw=0.8, color=f"C{k}",
                label="(V/2E) Γ² (each network's V, E)" if k == 0 else None)
    ax.set(xscale="log", yscale="log", xlabel=r"disturbance $\Gamma$ ($v_0 = \ell_0/\tau_0$)",
           ylabel=r"late-time $\langle\Delta\ell^2\rangle/\ell_0^2$",
           title="bond-strain law")
    readable_log_axis(ax.xaxis)
    readable_log_axis(ax.yaxis)
    ax.legend(fontsize=6.5)
    _gamma_panel(axes[len(names) + 1], gamma_scan)
    _window_panel(axes[len(names) + 2], window_scan)
    return fig


def _gamma_panel(ax, rows):
    names = list(dict.fromkeys(r["name"] for r in rows))
    for k, name in enumerate(names):
        for proto, mk, ls in (("none", "o", "-"), ("linear", "s", "--"),
                              ("linear+angular", "^", ":")):
            sel = sorted((r for r in rows if r["name"] == name and r["remove_momentum"] == proto),
                         key=lambda r: r["gamma"])
            if not sel:
                continue
            g = [r["gamma"] for r in sel]
            ax.errorbar(g, [r["late_ratio"] for r in sel], yerr=[r["late_ratio_err"] for r in sel],
                        fmt=mk, color=f"C{k}", ms=3.5, capsize=2, ls="none",
                        label=f"{_short(name, rows)}, removed: {proto}")
            ax.plot(g, [r["predicted_from_rigid_body"] for r in sel], ls=ls, color=f"C{k}",
                    lw=0.7)
            ax.plot(g, [r["predicted_soft_modes_crossover"] for r in sel], ls=ls,
                    color=f"C{k}", lw=1.6, alpha=0.35)
    ax.set(xscale="log", xlabel=r"disturbance $\Gamma$ ($\ell_0/\tau_0$)",
           ylabel=r"late $E_K/(E_P - E_{\min})$", title="late ratio against Γ")
    if rows:
        readable_log_axis(ax.xaxis)
    ax.plot([], [], color="0.3", lw=0.7, label="line: rigid-body share (harmonic)")
    ax.plot([], [], color="0.3", lw=1.6, alpha=0.35, label="band: soft-mode crossover")
    ax.legend(fontsize=5.5, loc="upper left")


def _window_panel(ax, rows):
    keys = list(dict.fromkeys((r["name"], r["gamma"], r["remove_momentum"]) for r in rows))
    for k, (name, g, proto) in enumerate(keys):
        sel = sorted((r for r in rows if (r["name"], r["gamma"], r["remove_momentum"])
                      == (name, g, proto)), key=lambda r: r["window"])
        ax.errorbar([r["window"] for r in sel], [r["late_ratio"] for r in sel],
                    yerr=[r["late_ratio_err"] for r in sel], fmt="o-", ms=3, capsize=2,
                    color=f"C{k}", lw=0.8,
                    label=f"{_short(name, rows)}, Γ = {g:g}, removed: {proto}")
    ax.set(xscale="log", xlabel=r"averaging window ($\tau_0$, from the late-time start)",
           ylabel=r"late $E_K/(E_P - E_{\min})$", title="late ratio against the window")
    if keys:
        readable_log_axis(ax.xaxis)
        ax.legend(fontsize=5.5)
    else:
        ax.text(0.5, 0.5, "no window scene", ha="center", transform=ax.transAxes)
