"""Work-precision (energy error against dt and against run time) and stability cases."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .. import networks
from . import STYLE, caption, readable_log_axis


def plot_work_precision(rows, fit):
    plt.rcParams.update(STYLE)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
    ok = [r for r in rows if r["outcome"] == "ok"]
    keys = list(dict.fromkeys((r["name"], r["gamma"]) for r in ok))
    names = list(dict.fromkeys(r["name"] for r in ok))
    gammas = sorted({r["gamma"] for r in ok})
    for name, g in keys:
        sel = sorted((r for r in ok if r["name"] == name and r["gamma"] == g),
                     key=lambda r: r["dt"])
        col = f"C{names.index(name)}"
        mk = "osD^v"[gammas.index(g) % 5]
        err = [max(r["max_rel_energy_error"], 1e-17) for r in sel]
        axes[0].plot([r["dt"] for r in sel], err, marker=mk, color=col, lw=0.8, ms=3)
        axes[1].plot([r["loop_seconds"] for r in sel], err, marker=mk, color=col, lw=0.8, ms=3)
    # one key for colour (network) and one for marker (Gamma), not one entry per curve
    for name in names:
        net = next(r["network"] for r in ok if r["name"] == name)
        axes[0].plot([], [], "-", color=f"C{names.index(name)}", lw=1.2,
                     label=networks.label(net))
    for g in gammas:
        axes[0].plot([], [], "osD^v"[gammas.index(g) % 5], color="0.35", ms=4,
                     label=f"Γ = {g:g}")
    if fit.get("slope") is not None:
        dts = np.array(sorted({r["dt"] for r in ok}))
        axes[0].plot(dts, fit["error_over_dt2_median"] * dts ** 2, "k--", lw=1,
                     label=f"{fit['error_over_dt2_median']:.2f} dt² "
                           f"(median slope {fit['slope']:.2f})")
    axes[0].set(xscale="log", yscale="log", xlabel=r"timestep dt ($\tau_0$)",
                ylabel=r"max$|E(t)-E_0|/(E_0-E_{\min})$", title="error against timestep")
    axes[0].legend(fontsize=7, ncol=2)
    axes[1].set(xscale="log", yscale="log", xlabel="LAMMPS loop time (s)",
                ylabel=r"max$|E(t)-E_0|/(E_0-E_{\min})$",
                title="error against run time (same runs)")
    # the loop times (and so this axis's span) vary from run to run: labels that cannot
    # collide whatever the span
    for ax in axes:
        readable_log_axis(ax.xaxis)
        readable_log_axis(ax.yaxis)
    caption(axes[0], "Maximum relative energy error max|E(t) − E0|/(E0 − E_min) of NVE runs "
                     "against the timestep dt, per network (colour) and Γ (marker), E_min "
                     "the relaxed network's energy; dashed: the median fit of C dt² with the "
                     "measured log-log slope. The curves of every network and Γ lie on one "
                     "line: the error relative to the disturbance energy depends on dt alone.")
    caption(axes[1], "The same runs' errors against the LAMMPS loop time (wall seconds, one "
                     "timing per run: a loop of milliseconds varies by tens of percent with "
                     "the machine's load): the cost of a precision.")
    return fig


OUTCOME_COLOURS = {"ok": "C2", "refused": "C0", "over budget": "C1", "blew up": "C3"}


def plot_stability(rows):
    plt.rcParams.update(STYLE)
    fig, ax = plt.subplots(figsize=(10, 0.32 * len(rows) + 1.2), constrained_layout=True)
    y = np.arange(len(rows))[::-1]
    for yi, r in zip(y, rows, strict=True):
        ratio = r["dt"] / r["dt_limit"]
        # a point (not a bar from an arbitrary origin on the log axis) at dt/limit
        ax.plot([ratio], [yi], "o", ms=6, color=OUTCOME_COLOURS.get(r["outcome"], "0.5"))
        err = r.get("max_rel_energy_error")
        txt = r["outcome"] + (f", error {err:.1e}" if err is not None else
                              ", error not finite (the run overflowed)"
                              if r["outcome"] == "blew up" else "")
        ax.text(ratio * 1.3, yi, txt, va="center", fontsize=6.5)
    ax.axvline(1.0, color="k", lw=0.8, ls="--")
    ax.set_yticks(y)
    ax.set_yticklabels([r["case"] for r in rows], fontsize=6.5)
    ratios = [r["dt"] / r["dt_limit"] for r in rows]
    ax.grid(axis="y", color="0.92", lw=0.6)
    ax.set(xscale="log", xlabel=r"dt / (2/$\omega_{max}$) (the limit is 1)",
           xlim=(0.5 * min(ratios), 8 * max(ratios)),  # room for the outcome text
           title="stiff and extreme cases: dt against the velocity-Verlet limit (dashed)")
    from matplotlib.patches import Patch

    ax.legend(handles=[Patch(color=c, label=k) for k, c in OUTCOME_COLOURS.items()
                       if any(r["outcome"] == k for r in rows)],
              fontsize=7, loc="lower right")
    caption(ax, "Each stiff or extreme case (row) at its timestep over the velocity-Verlet "
                "stability limit 2/ω_max (dashed: 1), coloured by outcome: ok, refused "
                "(before running), over budget (energy error above the budget, within the "
                "limit) or blew up (dt beyond the limit, or an error above 1 or not finite); "
                "the measured "
                "energy error beside.")
    return fig
