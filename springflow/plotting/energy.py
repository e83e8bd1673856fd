"""E_K/E_P against time, and the late-time bond-strain law."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from . import DODGE_NOTE, STYLE, caption, dodge, network_title, readable_log_axis
from .review import REFERENCE


def _label(net: dict, V: int) -> str:
    return network_title(net, V)


def _short(name: str, rows: list[dict]) -> str:
    """A network's human label with its size and state: "(7,3), V = 792, stress-free"."""
    r = next(x for x in rows if x["name"] == name)
    sf = "stress-free" if r.get("stress_free") else f"strained {100 * r['max_strain']:.2g}%"
    return f"{network_title(r['network'], r['V'])}, {sf}"


def plot_energy_ratio(series, cases, strain, late_time: float, gamma_scan=(),
                      window_scan=()):
    """Top row: one E_K/E_P(t) panel per network (replica mean, E_P above the relaxed
    minimum; late window shaded; the references 1, V/(V-2), (V+2)/(V-2) and the soft-mode
    prediction). Bottom row: <dl^2>/l0^2 against Gamma; the late ratio against Gamma per
    network and protocol with the rigid-body and crossover predictions; the late ratio
    against the averaging window."""
    plt.rcParams.update(STYLE)
    names = list(dict.fromkeys(run["network"]["name"] for run, *_ in series))
    ncol = max(len(names), 5)
    fig = plt.figure(figsize=(3.6 * ncol, 7.4), constrained_layout=True)
    top, bottom = fig.subfigures(2, 1)  # one row per network, one of four summaries
    harmonic = any(c["gamma"] <= HARMONIC_GAMMA for c in cases)  # the references panel
    axes = list(np.atleast_1d(top.subplots(1, max(len(names), 1)))[:len(names)]) \
        + list(bottom.subplots(1, 5 if harmonic else 4))
    t_end = series[-1][1][-1] if series else None  # the last series' end (one time grid)
    for ax, name in zip(axes, names, strict=False):
        _ratio_panel(ax, name, series, cases, late_time, t_end)
    if names:  # the same Gamma colours in every panel: one legend, under the top row
        handles, labels = axes[0].get_legend_handles_labels()
        top.legend(handles, labels, loc="outside lower center", ncol=len(labels),
                   fontsize=7, frameon=False)
    _strain_panel(axes[len(names)], strain)
    _gamma_panel(axes[len(names) + 1], gamma_scan)
    _window_panel(axes[len(names) + 2], window_scan)
    if harmonic:
        _references_panel(axes[len(names) + 3], cases)
    _virial_panel(axes[-1], cases)
    return fig


def _ratio_panel(ax, name, series, cases, late_time, t_end) -> None:
    """E_K/(E_P - E_min) of network ``name`` against time, one colour per Gamma, with its
    late means at the right edge (``t_end``, tau0)."""
    colours = plt.get_cmap("viridis")
    gammas = sorted({c["gamma"] for c in cases})
    for run, t, ek, ep in series:
        if run["network"]["name"] != name:
            continue
        g = run["disturbance"]["gamma"]
        col = colours(gammas.index(g) / max(1, len(gammas) - 1) * 0.85)
        above = (ep - run["minimum_energy"]).mean(axis=1)
        ok = (t > 0) & (above > 0)
        ratio = np.divide(ek.mean(axis=1), above, out=np.full_like(above, np.nan),
                          where=above > 0)
        tb, rb = log_bins(t[ok], ratio[ok], TIME_BINS)
        ax.plot(tb, rb, color=col, lw=1.1, label=rf"$\Gamma$ = {g:g}")
    case = next(c for c in cases if c["name"] == name)
    V = case["V"]
    ax.axhline(1.0, color="r", lw=0.8, label="1 (the references: their own panel)")
    ax.axvspan(late_time, t_end, color="0.9", zorder=0, label="late window")
    own = [c for c in cases if c["name"] == name]
    for j, c in enumerate(own):
        ax.errorbar(dodge(t_end * 1.15, j, len(own), 0.04), c["late_ratio"],
                    yerr=c["late_ratio_err"], fmt="o", ms=3, capsize=2,
                    label="late mean (shaded window)" if j == 0 else None,
                    color=colours(gammas.index(c["gamma"]) / max(1, len(gammas) - 1)
                                  * 0.85))
    top_y = max([1.3] + [1.03 * (c["late_ratio"] + (c["late_ratio_err"] or 0))
                         for c in own])
    low_y = min([0.8] + [0.97 * (c["late_ratio"] - (c["late_ratio_err"] or 0))
                         for c in own])
    sf = "stress-free" if case["stress_free"] else \
        f"strained, max strain {100 * case['max_strain']:.2g}%"
    ax.set(xscale="log", xlabel=r"time $t$ ($\tau_0$)",
           ylabel=r"$E_K/(E_P - E_{\min})$",
           title=f"{_label(case['network'], V)}\n{sf}".replace(" (", "\n("),
           ylim=(low_y, top_y))
    caption(ax, f"E_K/(E_P − E_min) of {_label(case['network'], V)} ({sf}) against "
                "time, the mean over replicas averaged in each of "
                f"{TIME_BINS} logarithmic time bins, one colour per Γ (E_min: the relaxed "
                "network's energy). Shaded: the late window the late means are taken "
                f"over (t ≥ {late_time:g} τ0); points at the right edge: those late means "
                "with their block-averaged standard errors, one per Γ side by side. Red: "
                "1; the equipartition references are told apart in the 'equipartition "
                "references' panel.")


def _strain_panel(ax, strain) -> None:
    """The late mean squared bond strain against Gamma, with the law (V/2E) Gamma^2."""
    snames = list(dict.fromkeys(s["name"] for s in strain))
    for k, name in enumerate(snames):
        rows = sorted((s for s in strain if s["name"] == name), key=lambda s: s["gamma"])
        g = np.array([s["gamma"] for s in rows])
        y = np.array([s["mean_sq_strain"] for s in rows])
        err = np.array([s["mean_sq_strain_err"] or 0.0 for s in rows])
        mk = "os^D"[k % 4]
        sf = "stress-free" if rows[0].get("stress_free") else "strained"
        ax.errorbar(dodge(g, k, len(snames), 0.03), y, yerr=err, fmt=mk, ms=4, capsize=2,
                    label=f"{_label(rows[0]['network'], rows[0]['V'])}, {sf}")
        pred = np.array([s["predicted"] for s in rows])
        ax.plot(g, pred, "-", lw=0.8, color=f"C{k}",
                label="(V/2E) Γ² (each network's V, E)" if k == 0 else None)
    ax.set(xscale="log", yscale="log",
           xlabel=r"disturbance $\Gamma$ (dimensionless: $v = \Gamma v_0 \xi$)",
           ylabel=r"late-time $\langle\Delta\ell^2\rangle/\ell_0^2$",
           title="bond-strain law")
    readable_log_axis(ax.xaxis)
    readable_log_axis(ax.yaxis)
    ax.legend(fontsize=6.5)
    caption(ax, "Late-time mean squared bond strain ⟨Δℓ²⟩/ℓ0² the disturbance adds (E_P "
                "above E_min), against Γ, one marker per network (standard errors over "
                "replicas); line: the equipartition law (V/2E) Γ² with each network's V and "
                f"number of springs E; {DODGE_NOTE}.")


TIME_BINS = 40
"""Logarithmic time bins the E_K/E_P series are averaged in (the raw series is noise at the
scale of the late excess)."""


def log_bins(t: np.ndarray, y: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Means of ``y`` over ``n`` logarithmically spaced bins of ``t`` (> 0), at each bin's
    mean time; empty bins left out."""
    edges = np.geomspace(t.min(), t.max() * (1 + 1e-12), n + 1)
    k = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, n - 1)
    count = np.bincount(k, minlength=n)
    keep = count > 0
    return ((np.bincount(k, t, n)[keep] / count[keep]),
            (np.bincount(k, y, n)[keep] / count[keep]))


HARMONIC_GAMMA = 1e-3
"""The references panel draws the late ratios of the harmonic cases, Gamma <= this (a run
without one has no such panel)."""


def _virial_panel(ax, cases):
    """E_K/(E_P - E_min) - 1 of every case beside its two measured terms of the virial
    identity, the mean extension A and the boundary term B, against Gamma per network."""
    rows = [c for c in cases if c.get("virial_identity")]
    names = list(dict.fromkeys(c["name"] for c in rows))
    for k, name in enumerate(names):
        sel = sorted((c for c in rows if c["name"] == name and c["remove_momentum"] == "none"),
                     key=lambda c: c["gamma"]) or sorted(
            (c for c in rows if c["name"] == name), key=lambda c: c["gamma"])
        g = [c["gamma"] for c in sel]
        vi = [c["virial_identity"] for c in sel]
        ax.plot(g, [v["ratio"] - 1 for v in vi], "o", color=f"C{k}", ms=4,
                label=_short(name, rows))
        ax.plot(g, [v["extension"] for v in vi], "-", color=f"C{k}", lw=1.0)
        ax.plot(g, [v["boundary"] for v in vi], ":", color=f"C{k}", lw=1.0)
    ax.axhline(0.0, color="0.6", lw=0.6)
    # symmetric log: the excess (about 0.01 to 0.2) and the large, cancelling A and B of
    # the harmonic cases (a window shorter than the slowest modes) on one axis
    ax.set_yscale("symlog", linthresh=0.01, linscale=0.5)
    ax.plot([], [], "o", color="0.3", ms=4, label="<K'>/<E_P - E_min> - 1")
    ax.plot([], [], "-", color="0.3", lw=1.0, label="A: mean bond extension")
    ax.plot([], [], ":", color="0.3", lw=1.0, label="B: boundary term [G]/(2T<E_P - E_min>)")
    ax.set(xscale="log", xlabel=r"disturbance $\Gamma$ (dimensionless)",
           ylabel="excess over 1", title="the excess, term by term")
    if rows:
        readable_log_axis(ax.xaxis)
        ax.legend(fontsize=5.5)
    else:
        ax.text(0.5, 0.5, "no run with the virial observables", ha="center",
                transform=ax.transAxes)
    caption(ax, "The exact virial identity ⟨K′⟩/⟨E_P − E_min⟩ = 1 + A + B over each case's "
                "late window (K′: kinetic energy in the centre-of-mass frame), measured term "
                "by term from the run's own files: points, the excess over 1; lines, the "
                "mean-extension term A = ℓ0⟨Σ(Δℓ − Δℓ0)⟩/⟨Σ(Δℓ² − Δℓ0²)⟩; dotted, the "
                "boundary term B = [G(t2) − G(t1)]/(2T⟨E_P − E_min⟩), G = Σ m r·v. "
                "Symmetric logarithmic axis (linear within ±0.01): at Γ ≤ 1e-4 A and B are "
                "each large and cancel, the window being shorter than the slowest modes. The "
                "identity's residual is in energy_ratio.json (virial_identity).")


def _references_panel(ax, cases):
    """The late ratio of the harmonic cases (Gamma <= 1e-3) beside each network's three
    references, 1, V/(V-2) and (V+2)/(V-2), on an axis where they are told apart."""
    names = list(dict.fromkeys(c["name"] for c in cases))
    # one code per meaning: the references by line style (all black), the protocols by
    # marker (all one colour)
    refs = (("1", lambda V: 1.0, "k", "-"), ("V/(V-2) (paper)", lambda V: V / (V - 2), "k", "--"),
            ("(V+2)/(V-2) (no momentum removal)", lambda V: (V + 2) / (V - 2), "k", ":"))
    for k, name in enumerate(names):
        c0 = next(c for c in cases if c["name"] == name)
        for lab, f, col, ls in refs:
            ax.plot([k - 0.35, k + 0.35], [f(c0["V"])] * 2, color=col, ls=ls, lw=1.2,
                    label=lab if k == 0 else None, gid=REFERENCE)
        low = sorted((c for c in cases if c["name"] == name and c["gamma"] <= HARMONIC_GAMMA),
                     key=lambda c: (c["remove_momentum"], c["gamma"]))
        for j, c in enumerate(low):
            mk = next(m for p, m, _ in PROTOCOLS if p == c["remove_momentum"])
            ax.errorbar(k - 0.2 + 0.4 * j / max(1, len(low) - 1), c["late_ratio"],
                        yerr=c["late_ratio_err"], fmt=mk, ms=3, capsize=2, color="C0")
    _protocol_key(ax, {c["remove_momentum"] for c in cases}, lines=False,
                  what="late mean, Γ ≤ 1e-3, ", colour="C0")
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels([network_title(next(c for c in cases if c["name"] == n)["network"],
                                      next(c for c in cases if c["name"] == n)["V"])
                        .replace(", ", "\n").replace(" (", "\n(") for n in names],
                       fontsize=6)
    ax.set(ylabel=r"late $E_K/(E_P - E_{\min})$", title="equipartition references",
           xlim=(-0.6, len(names) - 0.4))
    ax.legend(fontsize=6)
    caption(ax, "The harmonic cases (Γ ≤ 1e-3) on a scale that separates the three "
                "equipartition references of each network, told apart by line style: 1 "
                "(solid), V/(V−2) (the paper's, dashed) and (V+2)/(V−2) (dotted: the start's "
                "rigid-body kinetic energy kept, never shared with the springs). "
                "Markers (one colour): the momentum-removal protocol, as in the 'late ratio "
                "against Γ' panel.")


PROTOCOLS = (("none", "o", "-"), ("linear", "s", "--"), ("linear+angular", "^", ":"))
"""Momentum removal protocol: marker and line style."""


def _protocol_key(ax, protocols, lines: bool = True, what: str = "",
                  colour: str = "0.35") -> None:
    """Legend entries for the markers (and, with ``lines``, the line styles) of the
    momentum-removal protocols drawn."""
    for proto, mk, ls in PROTOCOLS:
        if proto in protocols:
            ax.plot([], [], mk, ls=ls if lines else "none", color=colour, ms=3.5, lw=0.7,
                    label=f"{what}momentum removed: {proto}")


def _gamma_panel(ax, rows):
    names = list(dict.fromkeys(r["name"] for r in rows))
    series = [(n, p) for n in names for p, _, _ in PROTOCOLS
              if any(r["name"] == n and r["remove_momentum"] == p for r in rows)]
    for k, name in enumerate(names):
        for proto, mk, ls in PROTOCOLS:
            sel = sorted((r for r in rows if r["name"] == name and r["remove_momentum"] == proto),
                         key=lambda r: r["gamma"])
            if not sel:
                continue
            g = [r["gamma"] for r in sel]
            ax.errorbar(dodge(g, series.index((name, proto)), len(series), 0.03),
                        [r["late_ratio"] for r in sel], yerr=[r["late_ratio_err"] for r in sel],
                        fmt=mk, color=f"C{k}", ms=3.5, capsize=2, ls="none")
            ax.plot(g, [r["predicted_from_rigid_body"] for r in sel], ls=ls, color=f"C{k}",
                    lw=0.7)
            ax.plot(g, [r["predicted_soft_modes_crossover"] for r in sel], ls=ls,
                    color=f"C{k}", lw=1.6, alpha=0.35)
        ax.plot([], [], "s", color=f"C{k}", label=_short(name, rows))
    ax.set(xscale="log", xlabel=r"disturbance $\Gamma$ (dimensionless)",
           ylabel=r"late $E_K/(E_P - E_{\min})$", title="late ratio against Γ")
    if rows:
        readable_log_axis(ax.xaxis)
    _protocol_key(ax, {r["remove_momentum"] for r in rows})
    ax.plot([], [], color="0.3", lw=0.7, label="thin line: rigid-body share (harmonic)")
    ax.plot([], [], color="0.3", lw=1.6, alpha=0.35,
            label="thick faint line: soft-mode crossover")
    ax.legend(fontsize=5.5, loc="upper left")
    caption(ax, "Late E_K/(E_P − E_min) against Γ per network (colour) and momentum-removal "
                "protocol (marker: none, linear, linear+angular), standard errors from block "
                "averages. Thin lines: the harmonic prediction with the kinetic energy the "
                "rigid-body motion keeps under each protocol; thick faint lines: the "
                "prediction with the soft modes below the crossover counted as quartic; "
                f"{DODGE_NOTE}.")


def _window_panel(ax, rows):
    keys = list(dict.fromkeys((r["name"], r["gamma"], r["remove_momentum"]) for r in rows))
    for k, (name, g, proto) in enumerate(keys):
        sel = sorted((r for r in rows if (r["name"], r["gamma"], r["remove_momentum"])
                      == (name, g, proto)), key=lambda r: r["window"])
        ax.errorbar(dodge([r["window"] for r in sel], k, len(keys), 0.03),
                    [r["late_ratio"] for r in sel],
                    yerr=[r["late_ratio_err"] for r in sel], fmt="o-", ms=3, capsize=2,
                    color=f"C{k}", lw=0.8,
                    label=f"{_short(name, rows)}, Γ = {g:g}"
                          + ("" if proto == "none" else f", removed: {proto}"))
    ax.set(xscale="log", xlabel=r"averaging window ($\tau_0$, from the late-time start)",
           ylabel=r"late $E_K/(E_P - E_{\min})$", title="late ratio against the window")
    if keys:
        readable_log_axis(ax.xaxis)
        ax.legend(fontsize=5.5)
    else:
        ax.text(0.5, 0.5, "no window scene", ha="center", transform=ax.transAxes)
    caption(ax, "Late E_K/(E_P − E_min) of the long runs against the averaging window "
                "(from the late-time start): a ratio that still drifts with the window is not "
                f"converged; {DODGE_NOTE}.")
