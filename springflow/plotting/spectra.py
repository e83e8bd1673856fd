"""Kinetic-energy spectra (paper Fig. 2), the omega_M table and the breathing mode."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .. import networks
from . import STYLE, caption, strain_tag


def _plain_log_ticks(axis) -> None:
    """A log axis spanning less than a decade or two: labels 0.5, 1, 2, 5 ... in plain
    numbers, no minor labels (matplotlib's 2x10^0 3x10^0 ... collide)."""
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter

    axis.set_major_locator(FixedLocator([0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100]))
    axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    axis.set_minor_formatter(NullFormatter())


def plot_spectra(panels, table, breathing):
    """Rows: one per main case (E_K(t), spectrum with dominant early frequencies and
    omega_M, T_i series, T_i histogram); last row: period of omega_M over networks and
    Gamma, and the breathing mode."""
    plt.rcParams.update(STYLE)
    nrow = len(panels) + 1
    fig = plt.figure(figsize=(13, 2.9 * nrow), constrained_layout=True)
    gs = fig.add_gridspec(nrow, 4)
    axes = [[fig.add_subplot(gs[r, c]) for c in range(4)] for r in range(nrow - 1)]
    axes.append([fig.add_subplot(gs[-1, :2]), fig.add_subplot(gs[-1, 2]),
                 fig.add_subplot(gs[-1, 3])])
    for row, (run, t, ek, spec, dom, wM, tmax, T) in zip(axes, panels, strict=False):
        g = run["disturbance"]["gamma"]
        lab = rf"$\Gamma$ = {g:g}, {networks.label(run['network'])}"
        _energy_panel(row[0], t, ek, lab)
        _spectrum_panel(row[1], spec, dom, wM)
        _separations_panel(row[2], tmax, T, wM)
        _separations_histogram(row[3], T, wM)
    last = axes[-1]
    _period_table_panel(last[0], table)
    _breathing_panel(last[1], breathing)
    _breathing_modes_panel(last[2], breathing)
    return fig


def _energy_panel(ax, t, ek, lab) -> None:
    """E_K(t) of one replica over the first 200 tau0, with an inset of 100 <= t <= 110."""
    sel = t <= 200
    # the energy's decade in the axis label, not as an offset text over the inset
    p = int(np.floor(np.log10(np.nanmax(np.abs(ek[sel])) or 1.0)))
    p = p if abs(p) >= 3 else 0
    unit = r"$k_0\ell_0^2$" if p == 0 else rf"$10^{{{p}}}\,k_0\ell_0^2$"
    ax.plot(t[sel], ek[sel] / 10.0 ** p, lw=0.5)
    ax.set(xlabel=r"$t$ ($\tau_0$)", ylabel=rf"$E_K$ ({unit})", title=lab)
    ins = ax.inset_axes([0.55, 0.6, 0.42, 0.35])
    z = (t >= 100) & (t <= 110)
    ins.plot(t[z], ek[z] / 10.0 ** p, lw=0.7)
    ins.tick_params(labelsize=6)
    caption(ax, f"Kinetic energy E_K(t) of {lab.replace('$', '').replace(chr(92), '')} "
                "(one replica) over the first 200 τ0; inset: 100 ≤ t ≤ 110.")


def _spectrum_panel(ax, spec, dom, wM) -> None:
    """The Fourier amplitude of E_K, the early dominant frequencies and omega_M."""
    ax.semilogy(spec.omega, spec.amplitude + 1e-300, lw=0.5, label=r"$t\in[0,1000]$")
    amp_d = np.interp(dom, spec.omega, spec.amplitude)
    ax.plot(dom, amp_d, "o", color="g", ms=3, label=r"dominant, $t\in[0,200]$")
    ax.axvline(wM, color="r", lw=0.8, label=rf"$\omega_M$ = {wM:.2f} (period {2*np.pi/wM:.2f})")
    ax.set(xlabel=r"$\omega$ ($\tau_0^{-1}$)", ylabel=r"$|\mathrm{FT}\,E_K|$ ($k_0\ell_0^2$)",
           xlim=(0, 1.5 * wM))
    ax.legend(fontsize=6)
    caption(ax, "Fourier amplitude of E_K(t) over t ∈ [0, 1000]; green dots: the dominant "
                "frequencies of t ∈ [0, 200]; red: ω_M, the highest-frequency peak of the "
                "spectrum above the amplitude cut (the bound of the spectrum), with its "
                "period 2π/ω_M.")


def _separations_panel(ax, tmax, T, wM) -> None:
    """T_i, the separations of adjacent maxima of E_K, against time."""
    ax.plot(tmax, T, ".", ms=1.5)
    ax.axhline(2 * np.pi / wM, color="r", lw=0.8, label=r"$2\pi/\omega_M$")
    ax.set(xlabel=r"$t$ ($\tau_0$)", ylabel=r"$T_i$ ($\tau_0$)", yscale="log")
    _plain_log_ticks(ax.yaxis)
    caption(ax, "T_i: the separations of adjacent maxima of E_K(t), against the "
                "time of the maximum; red: 2π/ω_M.")


def _separations_histogram(ax, T, wM) -> None:
    """The histogram of the T_i (log bins)."""
    ax.hist(T, bins=np.logspace(np.log10(max(T.min(), 1e-3)), np.log10(T.max()), 60))
    ax.axvline(2 * np.pi / wM, color="r", lw=0.8, label=r"$2\pi/\omega_M$")
    ax.set(xscale="log", xlabel=r"$T_i$ ($\tau_0$)", ylabel="count")
    _plain_log_ticks(ax.xaxis)
    ax.legend(fontsize=6)
    caption(ax, "Histogram of the T_i on the left (log bins); red: 2π/ω_M.")


def _period_table_panel(ax, table) -> None:
    """2 pi / omega_M of every network and Gamma of the table, against the paper's band."""
    names = list(dict.fromkeys(r["name"] for r in table))
    gammas = sorted({r["gamma"] for r in table})
    for k, g in enumerate(gammas):
        rows = [r for r in table if r["gamma"] == g]
        xs = [names.index(r["name"]) + 0.08 * (k - len(gammas) / 2) for r in rows]
        ax.plot(xs, [r["period_M"] for r in rows], "o", ms=4, label=rf"$\Gamma$ = {g:g}")
    ax.set_xticks(range(len(names)))
    labels = {r["name"]: networks.label(r["network"])
              + (strain_tag(r) if networks.family(r["network"]) == "amorphous" else "")
              for r in table}
    ax.set_xticklabels([labels[n] for n in names], rotation=90, fontsize=6)
    ax.axhspan(1.3, 1.5, color="0.9", label="paper: 1.4 ± 0.1")
    ax.set(ylabel=r"period of $\omega_M$ ($\tau_0$)", title=r"$2\pi/\omega_M$ by network")
    ax.legend(fontsize=6, ncol=4, loc="upper center")
    caption(ax, "The period 2π/ω_M of every network (x) and Γ (colour); shaded: the paper's "
                "1.4 ± 0.1 τ0.")


def _breathing_panel(ax, breathing) -> None:
    """R_g(t) of each breathing run."""
    for b in breathing:
        ax.plot(b["t"], b["rg"], lw=0.7,
                label=f"{networks.label(b['network'])}, radial {b['amplitude']:g} ℓ0: "
                      f"ω_g = {b['omega_g']:.3f}")
    ax.set(xlabel=r"$t$ ($\tau_0$)", ylabel=r"$R_g$ ($\ell_0$)", title="breathing mode")
    ax.legend(fontsize=6)
    caption(ax, "Radius of gyration R_g(t) after a radial (breathing) displacement of the "
                "relaxed network by the amplitude given (ℓ0); ω_g: the dominant frequency of "
                "R_g(t).")


def _breathing_modes_panel(ax, breathing) -> None:
    """The readings of omega_g per breathing run beside the Hessian's modes."""
    for k, b in enumerate(breathing):
        hw = b.get("hessian_omegas") or []
        ax.plot([k] * len(hw), hw, "_", ms=12, color="C0",
                label="lowest Hessian ω" if k == 0 else None)
        ax.plot(k, b["omega_g"], "o", color="r", label="ω_g (measured)" if k == 0 else None)
        if b.get("hessian_breathing_rayleigh"):
            ax.plot(k, b["hessian_breathing_rayleigh"], "s", mfc="none", color="k",
                    label="Rayleigh quotient of radial mode" if k == 0 else None)
        if b.get("omega_from_ek_spectrum"):
            ax.plot(k, b["omega_from_ek_spectrum"], "x", color="C1",
                    label="E_K spectrum / 2" if k == 0 else None)
        if b.get("ek_line"):
            ax.plot(k, b["ek_line"], "+", color="C4", ms=7,
                    label="E_K line itself" if k == 0 else None)
        radial = [m for m in b.get("hessian_radial_modes") or [] if m["omega"] > 0]
        for j, m in enumerate(radial):  # zero modes (omega = 0) have no place on a log axis
            ax.plot(k + 0.15, m["omega"], "^", ms=3 + 4 * m["overlap"], color="C2",
                    label="modes most like a radial motion (size: overlap)"
                    if k == 0 and j == 0 else None)
    ax.set(yscale="log", ylabel=r"$\omega$ ($\tau_0^{-1}$)", xticks=range(len(breathing)),
           title="ω_g and modes")
    ax.set_xticklabels([f"{networks.label(b['network'])}, {b['amplitude']:g} ℓ0"
                        for b in breathing], rotation=90, fontsize=6)
    ax.axhline(0.86, color="0.5", ls=":", lw=0.8, label="paper ω_g = 0.86")
    ax.set_ylim(top=1.6 * max(0.86, ax.dataLim.y1))  # the paper's line inside the axes
    ax.legend(fontsize=6)
    caption(ax, "The readings of ω_g per breathing run (x): the measured R_g frequency (red), "
                "the Rayleigh quotient of the radial displacement on the Hessian (open "
                "square), half the E_K line (cross), the E_K line itself (plus), the "
                "Hessian modes with the largest overlap with a radial motion (triangles, "
                "size: overlap; a zero mode of a flat-faced network, omega = 0, has no place "
                "on the log axis and is left out) and the lowest Hessian frequencies (bars); "
                "dotted: the paper's 0.86.")
