"""The speeds products' readings (``speeds`` and ``speeds_gaussian``): the most probable
speed against its equipartition value, and the relaxation time of the speed distribution
to Maxwell-Boltzmann under each definition."""

from __future__ import annotations

import math

import numpy as np

from ... import networks
from . import collect, reference, row

PAPER_VP = {"regular": 15.99, "amorphous": 15.96}
"""The paper's v_p on (10,0) and on the amorphous network at Gamma = 0.1 (no unit): their
ratio is unit-free."""


def v_p(data: dict, products: dict) -> list[dict]:
    """Per case: v_p (v0 units), v_p over its equipartition value sqrt(2 E0 / 3V) (half
    the disturbance energy kinetic), and per Gamma the regular over the amorphous v_p."""
    out = []
    cases = [c for c in data["cases"] if c.get("gamma") is not None]  # uniform starts
    for c in cases:
        at = {"network": c["name"], "gamma": c["gamma"],
              "family": networks.family(c["network"])}
        out.append(row("v_p", "fit", c["v_p"], None, f"{c['name']}, Gamma = {c['gamma']:g}, "
                       "v0 units", setup="paper", **at))
        if e := c.get("disturbance_energy_per_particle"):
            # half the disturbance energy kinetic: <v^2> = E0/V, v_p = sqrt(2 <v^2> / 3)
            out.append(row("v_p", "over_equipartition", c["v_p"] / math.sqrt(2 * e / 3), None,
                           f"{c['name']}, Gamma = {c['gamma']:g}: v_p / sqrt(2 E0 / 3V) "
                           "(equipartition of the disturbance energy, half kinetic)",
                           reference=reference(1.0, "equipartition", "rel", 0.05),
                           unit="1 (ratio)", **at))
    for g in dict.fromkeys(c["gamma"] for c in cases):
        reg = [c for c in cases if c["gamma"] == g and networks.family(c["network"]) == "regular"]
        am = [c for c in cases if c["gamma"] == g
              and networks.family(c["network"]) == "amorphous"]
        if reg and am:
            r, a = PAPER_VP["regular"], PAPER_VP["amorphous"]
            out.append(row("v_p", "regular_over_amorphous", reg[0]["v_p"] / am[0]["v_p"], None,
                           f"v_p regular / amorphous ({reg[0]['name']} / {am[0]['name']}), "
                           f"Gamma = {g:g}; paper {r} / {a}",
                           reference=reference(r / a, "paper", "rel", 0.02),
                           unit="1 (ratio)", gamma=g))
    return out


def relaxation(data: dict, products: dict) -> list[dict]:
    """"In about one characteristic time" as a completion time (the first time 95% of the
    excess delta_f(0) - floor has relaxed, per case; median (std) over the cases, with how
    far it moves on histograms thinned to 1/2 and 1/4 of the speeds), the 1/e time, the
    goodness-of-fit time and the noise-floor time."""
    cases = data["cases"]
    out = []
    done = [c for c in cases if c.get("completion_time") is not None]
    if done:
        v = np.array([c["completion_time"] for c in done], float)
        moves = {}
        for c in done:
            for f, x in (c.get("completion_time_thinned") or {}).items():
                if x is not None and np.isfinite(x) and c["completion_time"] > 0:
                    moves.setdefault(f, []).append(x / c["completion_time"] - 1)
        stab = "; ".join(f"thinned to {f} of the speeds: median {np.median(m):+.1%}, largest "
                         f"{max(m, key=abs):+.1%}"
                         for f, m in sorted(moves.items(), reverse=True))
        out.append(row("relaxation_time", "completion_median", float(np.median(v)),
                       float(v.std()), f"completion time (95% of delta_f(0) - floor relaxed): "
                       f"median (std) over {len(v)} cases; {stab or 'no thinned histograms'}",
                       n=len(v), setup="paper"))
    v = np.array([c["relaxation_time"] for c in cases])
    out.append(row("relaxation_time", "efold_median", float(np.median(v)), float(v.std()),
                   f"1/e time (delta_f at floor + (delta_f(0) - floor)/e): median (std) over "
                   f"{len(v)} cases", n=len(v)))
    for key, label in (("gof_time", "the time after which a chi-square test against "
                                    "Maxwell-Boltzmann (v_p from the kinetic energy) "
                                    "rejects at 5% in at most 5% of the frames"),
                       ("noise_floor_time", "the time delta_f reaches its noise floor")):
        v = np.array([c[key] for c in cases if c.get(key) is not None], float)
        v = v[np.isfinite(v)]
        out.append(row("relaxation_time", f"{key}_median",
                       float(np.median(v)) if len(v) else None,
                       float(v.std()) if len(v) else None,
                       f"{label}: median over {len(v)} cases" if len(v) else label, n=len(v)))
    return out + _spread(cases)


def _spread(cases: list[dict]) -> list[dict]:
    """Largest over smallest completion time over the disturbances and both families, its
    uncertainty how far the ratio moves on histograms thinned to half the speeds."""
    key = "completion_time"
    cases = [c for c in cases if c.get(key) is not None and math.isfinite(c[key]) and c[key] > 0]
    if len(cases) < 2:
        return []
    v = np.array([c[key] for c in cases])
    half = [c for c in cases if np.isfinite((c.get("completion_time_thinned") or {})
                                            .get("0.5", np.nan))]
    u = None
    if len(half) == len(cases):
        vh = np.array([c["completion_time_thinned"]["0.5"] for c in cases])
        u = float(abs(vh.max() / vh.min() - v.max() / v.min()))
    fams = sorted({networks.family(c["network"]) for c in cases})
    gam = sorted({c["gamma"] for c in cases if c.get("gamma") is not None})
    span = f"; Gamma {gam[0]:g} to {gam[-1]:g}" if gam else ""
    return [row("relaxation_spread", "max_over_min", float(v.max() / v.min()), u,
                f"max/min completion time over {len(cases)} cases ({', '.join(fams)}{span}; "
                "uncertainty: how far the ratio moves on histograms thinned to half the "
                "speeds)", n=len(cases), setup="paper")]


def readings(data: dict, products: dict) -> list[dict]:
    """The speeds products' table of readings (:mod:`springflow.products.tables`)."""
    return collect(data, products, (v_p, relaxation))
