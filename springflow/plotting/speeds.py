"""Speed distributions and their relaxation to Maxwell--Boltzmann (paper Figs. 5, 6)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .. import disturbances, networks
from ..analysis.speeds import noise_floor_level
from . import STYLE, caption, family_linestyle, family_linestyle_key, strain_tag


def _case(run):
    return disturbances.label(run["disturbance"])


def _reach(x, f, fraction: float = 1e-3) -> float:
    """The largest ``x`` where ``f`` is above ``fraction`` of its maximum (the axis ends
    there, not at the histogram's empty top bins)."""
    x, f = np.asarray(x, float), np.asarray(f, float)
    idx = np.flatnonzero(f > fraction * np.nanmax(f))
    return float(x[idx[-1]]) if len(idx) else float(np.nanmax(x))


def plot_speeds(results, kind):
    """The speed distributions at the start and late (in units of each fit's v_p), the
    distance delta_f(t) from Maxwell-Boltzmann, and the prestress pair at one V."""
    plt.rcParams.update(STYLE)
    names = list(dict.fromkeys(run["network"]["name"] for run, _ in results))
    pair = names[2:]  # further networks: the prestress comparison at one V
    # the start, one late panel per network (at most two), delta_f, the prestress pair:
    # three in a row, two over two, or three over two (near the page's aspect)
    fig, axes = _layout(2 + min(len(names), 2) + bool(pair))
    axes = axes[:1 + min(len(names), 2)] + [None] * (2 - min(len(names), 2)) \
        + axes[1 + min(len(names), 2):]
    # pick the middle disturbance for the distribution panels
    keys = sorted({_case(run) for run, _ in results})
    pick = keys[len(keys) // 2]
    for k, name in enumerate(names[:2]):
        sel = [(run, r) for run, r in results if run["network"]["name"] == name
               and _case(run) == pick]
        if not sel:
            continue
        run, r = sel[0]
        if k == 0:
            _initial_panel(axes[0], run, r, pick)
        # every disturbance of this network, in units of its fitted v_p: all fall on one
        # Maxwell-Boltzmann curve if each has relaxed to one
        _late_panel(axes[1 + k], results, name, run)
    _delta_f_panel(axes[3], results, names)
    if pair:
        _prestress_panel(axes[4], results, pair)
    return fig


def _layout(n: int):
    """A figure of ``n`` panels: three in a row, two over two, or three over two."""
    if n == 5:
        fig = plt.figure(figsize=(11, 7.2), constrained_layout=True)
        gs = fig.add_gridspec(2, 6)
        axes = [fig.add_subplot(gs[0, 2 * k:2 * k + 2]) for k in range(3)] \
            + [fig.add_subplot(gs[1, :3]), fig.add_subplot(gs[1, 3:])]
    else:
        fig = plt.figure(figsize=(8.5, 7.0) if n == 4 else (11, 3.8),
                         constrained_layout=True)
        gs = fig.add_gridspec(*((2, 2) if n == 4 else (1, n)))
        axes = [fig.add_subplot(gs[k // gs.ncols, k % gs.ncols]) for k in range(n)]
    return fig, axes


def _initial_panel(ax0, run, r, pick) -> None:
    """The speed distribution at t = 0 of the disturbance ``pick``."""
    ax0.step(r["centres"], r["f_first"], where="mid",
             label=f"{networks.label(run['network'])}, t = 0")
    ax0.set(xlabel=r"speed $v$ ($v_0$)", ylabel=r"$f(v)$ ($v_0^{-1}$)",
            title=f"initial\n{pick}", xlim=(0, 1.15 * _reach(r["centres"],
                                                            r["f_first"])))
    ax0.legend(fontsize=7)
    caption(ax0, f"The speed distribution f(v) of every particle of every replica at "
                 f"t = 0 ({pick}).")


def _late_panel(ax, results, name, run) -> None:
    """Network ``name``'s late distributions of every disturbance, in units of v_p."""
    own = sorted(((rn, rr) for rn, rr in results if rn["network"]["name"] == name),
                 key=lambda s: _case(s[0]))
    for j, (rn, rr) in enumerate(own):
        ax.step(rr["centres"] / rr["v_p"], rr["f_last"] * rr["v_p"], where="mid",
                lw=0.9, color=f"C{j % 10}",
                label=rf"{_case(rn)}, $v_p$ = {rr['v_p']:.3g} $v_0$")
    top = 1.1 * max([3.0] + [_reach(rr["centres"] / rr["v_p"], rr["f_last"])
                             for _, rr in own])
    u = np.linspace(0, top, 200)
    ax.plot(u, 4 / np.sqrt(np.pi) * u * u * np.exp(-u * u), "k--", lw=0.9,
            label="Maxwell-Boltzmann")
    ax.set(xlabel=r"$v/v_p$", ylabel=r"$v_p\,f(v)$", xlim=(0, top),
           title=f"{networks.label(run['network'])}\nlate, every disturbance")
    ax.legend(fontsize=7)
    caption(ax, f"{networks.label(run['network'])}: the late speed distributions of every "
                "disturbance in units of each one's fitted most probable speed v_p; dashed: "
                "the Maxwell-Boltzmann distribution (all curves fall on it once relaxed).")


def _delta_f_panel(ax, results, names) -> None:
    """delta_f(t) of the first two networks of ``names``, per disturbance, with the noise
    floor."""
    cases = sorted({_case(run) for run, _ in results})
    first_family = networks.family(results[0][0]["network"]) if results else None
    floors = []
    for run, r in results:
        if run["network"]["name"] not in names[:2]:
            continue
        fam = networks.family(run["network"])
        ls = family_linestyle(fam)
        col = f"C{cases.index(_case(run)) % 10}"
        ok = r["times"] > 0
        ax.plot(r["times"][ok], r["delta_f"][ok], ls, color=col, lw=0.9,
                label=f"{_case(run)}" if fam == first_family else None)
        floors.append(noise_floor_level(r["delta_f"][ok]))
    if floors:
        ax.axhline(float(np.median(floors)), color="0.4", lw=0.8, ls=(0, (1, 2)),
                   label="noise floor (median over the curves)")
    ax.set(xscale="log", yscale="log", xlabel=r"$t$ ($\tau_0$)", ylabel=r"$\delta f(t)$",
           title=family_linestyle_key(networks.family(run["network"]) for run, _ in results
                                         if run["network"]["name"] in names[:2]))
    ax.legend(fontsize=7)
    caption(ax, "δf(t) = ∫(f_t − f0)² dv / ∫f0² dv, the distance of the speed distribution at "
                "time t from the Maxwell-Boltzmann fit f0 to the last frames, per disturbance "
                "(colour); the line style tells the network family. Its fall to a noise floor "
                "(set by the number of particles x replicas; grey dots: the median over the "
                "curves of each one's floor, the median of its last quarter plus two standard "
                "deviations) is the relaxation.")


def _prestress_panel(ax, results, pair) -> None:
    """delta_f(t) of the stress-free and the strained network of one V."""
    cases = sorted({_case(run) for run, _ in results})
    for k, name in enumerate(pair):
        for run, r in results:
            if run["network"]["name"] != name:
                continue
            ok = r["times"] > 0
            tag = strain_tag({"stress_free": run["stress_free"],
                              "max_strain": run["max_strain"]})
            ax.plot(r["times"][ok], r["delta_f"][ok], "-:"[k % 2],
                    color=f"C{cases.index(_case(run)) % 10}", lw=0.9,
                    label=f"{networks.label(run['network'])}{tag}"
                    if _case(run) == cases[0] else None)
    ax.set(xscale="log", yscale="log", xlabel=r"$t$ ($\tau_0$)", ylabel=r"$\delta f(t)$",
           title="prestress at one V (colours: as left)")
    ax.legend(fontsize=7)
    caption(ax, "δf(t) of a stress-free and a strained amorphous network of one V "
                "(line style), colours the disturbances as in the panel on the left: the "
                "effect of prestress alone.")
