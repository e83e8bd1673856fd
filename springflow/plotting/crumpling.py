"""Crumpling transition (paper Fig. 3): R_g^2/R^2(t), snapshots, collapse times."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .. import networks
from . import DODGE_NOTE, STYLE, caption, dodge, network_title, strain_tag

MAX_TRACE_GAMMAS = 7
"""Most disturbances panel (a) draws in one colour scale: seven steps of plasma are told
apart (the figure review's colour distance), eleven are not."""


def _adjacent_segments(g: np.ndarray, grid: list[float]) -> list[slice]:
    """Runs of consecutive points of ``g`` (sorted) that are neighbours on ``grid`` (the
    Gammas of the panel): a line joins two points only where no Gamma between them was
    run for another network and skipped for this one."""
    pos = [grid.index(x) for x in g]
    cuts = [0] + [k for k in range(1, len(pos)) if pos[k] != pos[k - 1] + 1] + [len(pos)]
    return [slice(a, b) for a, b in zip(cuts[:-1], cuts[1:], strict=True)]


def shown_gammas(gammas: list[float], at_most: int = MAX_TRACE_GAMMAS) -> list[float]:
    """The disturbances panel (a) draws: all when at most ``at_most``, else ``at_most`` of
    them evenly spaced by rank, the smallest and largest included (colours of one scale for
    more are closer than the figure review's perceptual distance)."""
    if len(gammas) <= at_most:
        return list(gammas)
    idx = np.unique(np.round(np.linspace(0, len(gammas) - 1, at_most)).astype(int))
    return [gammas[i] for i in idx]


def trace_colours(gammas: list[float]) -> dict[float, tuple]:
    """Panel (a)'s colour of each disturbance: evenly spaced by rank on plasma's first
    90% (its last tenth is too pale on white)."""
    cmap = plt.get_cmap("plasma")
    return {g: cmap(k / max(1, len(gammas) - 1) * 0.9) for k, g in enumerate(gammas)}


def plot_crumpling(series, collapse, snapshots, threshold, snap_run, triangles=None,
                   dt_eq=None, gamma_c=None, family_ratio=None):
    """Top: R_g^2/R^2 against time per Gamma, and two snapshots of replica 0; bottom: the
    collapse time against Gamma per family, and the dt check when it has per-Gamma rows."""
    plt.rcParams.update(STYLE)
    fig = plt.figure(figsize=(13, 6.2), constrained_layout=True)
    gs = fig.add_gridspec(2, 12)
    name = _traces_panel(fig.add_subplot(gs[0, :6]), series, snapshots, threshold)
    _snapshot_panels(fig, gs, snapshots, triangles, snap_run, name)
    width = 4 if dt_eq and dt_eq.get("per_gamma") else 6
    for k, fam in enumerate(sorted(networks.FAMILIES)):
        _collapse_panel(fig.add_subplot(gs[1, width * k:width * (k + 1)]), fam, collapse,
                        family_ratio, gamma_c)
    if width == 4:
        plot_dt_check(fig.add_subplot(gs[1, 8:]), dt_eq)
    return fig


def _traces_panel(ax, series, snapshots, threshold) -> str:
    """R_g^2/R^2 against time, one colour per Gamma shown; returns the network's label."""
    ran = sorted({r["disturbance"]["gamma"] for r, *_ in series})
    gammas = shown_gammas(ran)
    colour = trace_colours(gammas)
    for run, t, y in sorted(series, key=lambda s: s[0]["disturbance"]["gamma"]):
        g = run["disturbance"]["gamma"]
        if g not in colour:
            continue
        col = colour[g]
        ax.plot(t, y[:, 0], color=col, lw=0.9, label=rf"$\Gamma$ = {g:g}")
        for k in range(1, y.shape[1]):
            ax.plot(t, y[:, k], color=col, lw=0.3, alpha=0.5)
    ax.axhline(threshold, color="k", ls="--", lw=0.7, label=f"collapse threshold {threshold:g}")
    if snapshots:
        for ts, _ in snapshots:
            ax.axvline(ts, color="0.5", lw=0.5, ls=":")
    name = networks.label(series[0][0]["network"]) if series else ""
    ax.set(xlabel=r"$t$ ($\tau_0$)", ylabel=r"$R_g^2/R^2$",
           title=f"{name}: replica 0 bold, others thin (dotted: snapshot times)")
    ax.legend(fontsize=6, ncol=2)
    which = "every disturbance Γ" if gammas == ran else "the disturbances Γ shown"
    caption(ax, f"R_g²/R² of {name} against time t (τ0) for {which} (colour): "
                "replica 0 bold, the others thin; R is the radius of gyration of the relaxed, "
                f"undisturbed network. Dashed: the collapse threshold {threshold:g}; dotted "
                "verticals: the times of the snapshots beside."
                + ("" if gammas == ran else
                   f" Shown: {len(gammas)} of the {len(ran)} Γ run, evenly spaced (more "
                   "colours of one scale would not be told apart); (d) and (e) have all."))
    return name


def _snapshot_panels(fig, gs, snapshots, triangles, snap_run, name) -> None:
    """Replica 0 before and after its collapse: the triangulated surface, centred."""
    from matplotlib import colors

    from .shapes import draw_surface

    elev, azim = np.radians(20.0), np.radians(35.0)
    eye = np.array([np.cos(elev) * np.cos(azim), np.cos(elev) * np.sin(azim), np.sin(elev)])
    for k, (ts, x) in enumerate(snapshots[:2]):
        a3 = fig.add_subplot(gs[0, 6 + 3 * k:9 + 3 * k], projection="3d")
        x = x - x.mean(axis=0)
        if triangles is not None:  # the triangulated surface, shaded (one colour)
            draw_surface(a3, x, triangles, np.tile(colors.to_rgba("C0"), (len(triangles), 1)),
                         eye, cull=False)
        else:
            a3.scatter(*x.T, s=1.5, color="C0")
        a3.view_init(20.0, 35.0)
        r = np.abs(x).max()
        a3.set(xlim=(-r, r), ylim=(-r, r), zlim=(-r, r))
        a3.set_box_aspect((1, 1, 1))
        a3.set_axis_off()
        a3.set_title(rf"t = {ts:.0f} $\tau_0$, $\Gamma$ = {snap_run['disturbance']['gamma']:g}")
        caption(a3, f"Replica 0 of {name} at Γ = {snap_run['disturbance']['gamma']:g}, "
                    f"t = {ts:.0f} τ0: the triangulated surface, centred"
                    + (" (before the collapse)." if k == 0 else " (after the collapse)."))


def _collapse_panel(ax, fam, collapse, family_ratio, gamma_c) -> None:
    """The mean collapse time against Gamma of one family's networks, with Gamma_c."""
    rows = [c for c in collapse if c["family"] == fam]
    names = list(dict.fromkeys(c["name"] for c in rows))
    grid = sorted({c["gamma"] for c in rows})
    censored_shown = partial_shown = False
    for j, name in enumerate(names):
        sel = sorted((c for c in rows if c["name"] == name), key=lambda c: c["gamma"])
        g = np.array([c["gamma"] for c in sel])
        win = np.array([c["window"] for c in sel], float)
        mean, err, part, none = _durations(sel)
        ok = ~none
        step = 0.5 * (grid[-1] - grid[0]) / max(1, len(grid) - 1) / max(1, len(names))
        gx = dodge(g, j, len(names), step, log=False)
        label = network_title(sel[0]["network"], sel[0]["V"]) + strain_tag(sel[0])
        for sub, mfc in ((ok & ~part, f"C{j}"), (ok & part, "white")):
            if sub.any():  # the network's legend entry on the first set drawn
                ax.errorbar(gx[sub], mean[sub], yerr=err[sub], fmt="o", ms=3, capsize=2,
                            color=f"C{j}", mfc=mfc, ls="none", label=label)
                label = None
        for seg in _adjacent_segments(g[ok], grid):
            ax.plot(gx[ok][seg], mean[ok][seg], "-", lw=0.9, color=f"C{j}")
        if none.any():
            ax.plot(gx[none], win[none], "v", color=f"C{j}", mfc="none")
            censored_shown = True
        partial_shown = partial_shown or bool((ok & part).any())
    if censored_shown:
        ax.plot([], [], "v", color="0.4", mfc="none", label="none collapsed within the window")
    if partial_shown:
        ax.plot([], [], "o", color="k", mfc="white",
                label="some outlived the window: a lower bound")
    _gamma_c_marks(ax, fam, family_ratio, gamma_c)
    ax.set(yscale="log", xlabel=r"disturbance $\Gamma$ (dimensionless)",
           ylabel=r"mean $\tau_c$ ($\tau_0$), 95% interval", title=f"{fam} networks")
    ax.legend(fontsize=6)
    caption(ax, f"Collapse time τ_c of the {fam} networks against Γ, the report's "
                "statistic: the mean over the replicas of the time until R_g²/R² passes "
                "the deepest threshold (the end of the collapse), with its 95% interval "
                "(± 2 standard errors); open circles: some replicas outlived the window, "
                "so the mean is restricted to it, a lower bound. Open triangles at the "
                "window's length: no replica collapsed. " + DODGE_NOTE.capitalize()
                + " (the networks share the Γ grid). Lines join only "
                "Gammas adjacent on the panel's grid. Dashed vertical: Γ_c where τ_c(Γ) "
                "diverges (the paper's red lines: 1/τ_c extrapolated to zero per network, "
                "the mean over the family's size-matched networks), the grey band its "
                "95% bootstrap interval; black triangle at the top: the Γ at which half "
                "of the family's replicas collapse within the window (the two can "
                "coincide).")


def _gamma_c_marks(ax, fam: str, family_ratio, gamma_c) -> None:
    """The family's two Gamma_c readings in two kinds of mark, so that they stay apart
    where their values coincide: where tau_c diverges, a dashed line over its 95%
    bootstrap band; half collapsed, a triangle at the top of the panel."""
    fr = family_ratio or {}
    div = (fr.get("family_gamma_c") or {}).get(fam)
    if div is not None:
        band = (fr.get("family_interval") or {}).get(fam)
        if band:
            ax.axvspan(*band, color="0.85", lw=0, zorder=0, gid="reference")
        ax.axvline(div, color="k", ls="--", lw=0.9, gid="reference",
                   label=rf"$\Gamma_c$ = {div:.3g} (where $\tau_c$ diverges)"
                         + (", 95% band" if band else ""))
    gc = (gamma_c or {}).get(fam) or {}
    if gc.get("gamma_c") is not None:
        ax.plot([gc["gamma_c"]], [0.95], "v", ms=6, color="k", gid="reference",
                transform=ax.get_xaxis_transform(),
                label=rf"$\Gamma_c$ = {gc['gamma_c']:.3g} (half collapsed"
                      + (", upper bound)" if gc.get("upper_bound") else ")"))


def _durations(rows: list[dict]):
    """(mean, 2 standard errors, restricted, none collapsed) arrays of collapse rows: the
    report's mean duration (``tau_c_mean``), or for a product without it the Kaplan-Meier
    median and its interval's half-width."""
    if all(r.get("tau_c_mean") for r in rows):
        d = [r["tau_c_mean"] for r in rows]
        mean = np.array([x["mean"] for x in d], float)
        err = 2 * np.nan_to_num(np.array([x["sem"] for x in d], float))
        part = np.array([0 < x["censored"] for x in d])
        none = np.array([x["censored"] == x["replicas"] for x in d])
        return mean, err, part & ~none, none
    med = np.array([r["median_tau_c"] for r in rows], float)
    half = np.nan_to_num((np.array([r["ci_high"] for r in rows], float)
                          - np.array([r["ci_low"] for r in rows], float)) / 2)
    return med, half, np.zeros(len(rows), bool), np.isnan(med)


def plot_dt_check(ax, dt_eq) -> None:
    """Ratio of restricted mean collapse times at the larger dt over the reference dt,
    per Gamma with its 90% bootstrap interval, and the equivalence band."""
    rows = dt_eq["per_gamma"]
    m = dt_eq["margin"]
    g = np.array([r["gamma"] for r in rows])
    ratio = np.array([r["ratio"] for r in rows])
    lo = np.array([r["low"] for r in rows])
    hi = np.array([r["high"] for r in rows])
    counts = np.array([r["counts"] for r in rows], bool)
    ax.axhspan(1 - m, 1 + m, color="0.9", label=f"equivalence margin $\\pm${m:.0%}")
    ax.axhline(1.0, color="k", lw=0.6)
    for sel, fmt, lab in ((counts, "o", "both arms >= half collapsed"),
                          (~counts, "s", "fewer collapsed (window-bound)")):
        if sel.any():
            ax.errorbar(g[sel], ratio[sel], yerr=[ratio[sel] - lo[sel], hi[sel] - ratio[sel]],
                        fmt=fmt, ms=3, capsize=2, color="C3" if fmt == "o" else "0.5",
                        mfc="C3" if fmt == "o" else "none", label=lab)
    p = dt_eq.get("pooled")
    title = "dt check"
    if p:
        title += (f"\npooled {p['ratio']:.3f} [{p['low']:.3f}, {p['high']:.3f}]: "
                  + ("equivalent" if p["equivalent"] else "not shown equivalent"))
    dts = rows[0]["dt_test"], rows[0]["dt_reference"]
    ax.set(xlabel=r"disturbance $\Gamma$ (dimensionless)",
           ylabel=rf"$\bar\tau_c$(dt = {dts[0]:g}) / $\bar\tau_c$(dt = {dts[1]:g})",
           title=title)
    ax.legend(fontsize=6)
    caption(ax, f"Timestep check: ratio of the restricted mean collapse times at dt = "
                f"{dts[0]:g} and dt = {dts[1]:g} (same starts) per Γ with its 90% bootstrap "
                f"interval; shaded: the ±{m:.0%} equivalence margin (a TOST: equivalent when "
                "the interval lies inside). Filled: both arms at least half collapsed; open "
                "squares: fewer (the window bounds the means).")
