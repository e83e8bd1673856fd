"""Claims of the paper's Sec. III D and Appendix: the most probable speed and the
relaxation of the speed distribution to Maxwell-Boltzmann."""

from __future__ import annotations

import math

import numpy as np

from ... import networks
from ..bands import band
from ..base import Claim, Reading, Tolerance, get, same_gamma

VP_GAMMA = 0.1
"""The Gamma of the paper's v_p values."""
PAPER_VP = {"regular": 15.99, "amorphous": 15.96}
"""The paper's v_p on (10,0) and on the amorphous network at Gamma = 0.1 (no unit)."""
RELAX_TOL = band("in about one")

PRODUCT = "speeds"
"""The product the claims of Sec. III D read (the Appendix's: ``speeds_gaussian``)."""


def _vp(p, claim):
    for c in get(p, PRODUCT)["cases"]:
        if networks.family(c["network"]) == "regular" and same_gamma(c["gamma"], VP_GAMMA):
            return c["v_p"], None, f"{c['name']}, Gamma = {VP_GAMMA:g}, v0 units"
    return None, None, ""


def _vp_readings(p, claim):
    """Unit-free comparisons the paper's statements imply: v_p against its equipartition
    value from the disturbance energy, and regular against amorphous."""
    cases = [c for c in get(p, PRODUCT)["cases"] if same_gamma(c.get("gamma", -1), VP_GAMMA)]
    out = []
    for c in cases:
        e = c.get("disturbance_energy_per_particle")
        if e:
            # half the disturbance energy kinetic: <v^2> = E0/V, v_p = sqrt(2 <v^2> / 3)
            ref = math.sqrt(2 * e / 3)
            out.append(Reading(f"{c['name']}, Gamma = {VP_GAMMA:g}: v_p / sqrt(2 E0 / 3V) "
                               "(equipartition of the disturbance energy, half kinetic)",
                               c["v_p"] / ref, None, 1.0, Tolerance("rel", 0.05), "1 (ratio)",
                               "equipartition"))
    reg = [c for c in cases if networks.family(c["network"]) == "regular"]
    am = [c for c in cases if networks.family(c["network"]) == "amorphous"]
    if reg and am:
        r, a = PAPER_VP["regular"], PAPER_VP["amorphous"]
        out.append(Reading(f"v_p regular / amorphous ({reg[0]['name']} / {am[0]['name']}), "
                           f"Gamma = {VP_GAMMA:g}; paper {r} / {a}",
                           reg[0]["v_p"] / am[0]["v_p"], None, r / a, Tolerance("rel", 0.02),
                           "1 (ratio)", "paper"))
    return out


def _relax_time_readings(p, claim):
    cases = get(p, claim.product)["cases"]
    m, u, how = _relax_efold(p, claim)
    out = [Reading(f"1/e time (delta_f at floor + (delta_f(0) - floor)/e): {how}", m, u,
                   claim.paper_value, claim.tolerance, claim.unit)]
    for key, label in (("gof_time", "the time after which a chi-square test against "
                                    "Maxwell-Boltzmann (v_p from the kinetic energy) "
                                    "rejects at 5% in at most 5% of the frames"),
                       ("noise_floor_time", "the time delta_f reaches its noise floor")):
        v = np.array([c[key] for c in cases if c.get(key) is not None], float)
        v = v[np.isfinite(v)]
        if len(v):
            out.append(Reading(f"{label}: median over {len(v)} cases", float(np.median(v)),
                               float(v.std()), claim.paper_value, claim.tolerance,
                               claim.unit))
        else:
            out.append(Reading(label, None, None, claim.paper_value, claim.tolerance,
                               claim.unit))
    return out


def _relax_time(p, claim):
    """"In about one characteristic time" is a completion time: the first time 95% of the
    excess delta_f(0) - floor has relaxed, per case; the median (std) over the cases, and
    how far it moves on histograms thinned to 1/2 and 1/4 of the speeds (as if 1/2 and
    1/4 of the replicas had run)."""
    cases = [c for c in get(p, claim.product)["cases"] if c.get("completion_time") is not None]
    if not cases:
        return None, None, "the product has no completion_time (rerun it)"
    v = np.array([c["completion_time"] for c in cases], float)
    moves = {}
    for c in cases:
        for f, x in (c.get("completion_time_thinned") or {}).items():
            if x is not None and np.isfinite(x) and c["completion_time"] > 0:
                moves.setdefault(f, []).append(x / c["completion_time"] - 1)
    stab = "; ".join(f"thinned to {f} of the speeds: median {np.median(m):+.1%}, largest "
                     f"{max(m, key=abs):+.1%}" for f, m in sorted(moves.items(), reverse=True))
    return float(np.median(v)), float(v.std()), (
        f"completion time (95% of delta_f(0) - floor relaxed): median (std) over {len(v)} "
        f"cases; {stab or 'no thinned histograms'}")


def _relax_efold(p, claim):
    v = np.array([c["relaxation_time"] for c in get(p, claim.product)["cases"]])
    return float(np.median(v)), float(v.std()), f"median (std) over {len(v)} cases"


def _relax_spread(p, claim):
    """Largest over smallest relaxation time (the primary reading's, per case) over the
    disturbances and both families of the uniform starts."""
    key = "completion_time"
    cases = [c for c in get(p, PRODUCT)["cases"]
             if c.get(key) is not None and math.isfinite(c[key]) and c[key] > 0]
    if len(cases) < 2:
        return None, None, "needs two cases with a completion time"
    v = np.array([c[key] for c in cases])
    # the uncertainty: how far thinning to half the speeds moves the ratio (sampling noise)
    half = [c for c in cases if np.isfinite((c.get("completion_time_thinned") or {})
                                            .get("0.5", np.nan))]
    u = None
    if len(half) == len(cases):
        vh = np.array([c["completion_time_thinned"]["0.5"] for c in cases])
        u = float(abs(vh.max() / vh.min() - v.max() / v.min()))
    fams = sorted({networks.family(c["network"]) for c in cases})
    gam = sorted({c["gamma"] for c in cases})
    return float(v.max() / v.min()), u, (
        f"max/min completion time over {len(cases)} cases ({', '.join(fams)}; Gamma "
        f"{gam[0]:g} to {gam[-1]:g}; uncertainty: how far the ratio moves on histograms "
        "thinned to half the speeds)")


CLAIMS = [
    Claim("relaxation_insensitive", "III D", "the relaxation time is insensitive to Gamma and "
          "to regularity", 1.0, "1 (ratio)", band("insensitive"), PRODUCT, _relax_spread,
          words="insensitive",
          quote=("indicates that the relaxation time $\\tau_{r}$ is insensitive to the "
                 "disturbance strength $\\Gamma$ and the regularity of the spring network."),
          statistic="the coincidence of the delta_f curves of regular and amorphous networks, "
                    "Gamma in [0.001, 0.2]",
          depends_on=("relaxation_uniform",)),
    Claim("v_p", "III D", "v_p = 15.99 on (10,0) at Gamma = 0.1", PAPER_VP["regular"],
          "v0 = l0/tau0", band("= (four figures)"), PRODUCT, _vp,
          "the paper states no unit for v_p",
          not_comparable="the paper's 15.99 has no unit, and no unit of this study (l0/tau0 "
          "at Gamma = 0.1 gives v_p ~ 0.06) makes it comparable; the readings compare the "
          "unit-free quantities its statements imply", readings=_vp_readings,
          params={"gamma": VP_GAMMA},
          words="= (four figures)",
          quote=("$v_p=15.99$ and $15.96$ in Figs.~\\ref{v}(b) and \\ref{v}(c), "
                 "respectively."),
          statistic="a Maxwell-Boltzmann fit of the late speed distribution, Gamma = 0.1"),
    Claim("relaxation_uniform", "III D", "the speed distribution relaxes to Maxwell-Boltzmann "
          "in about one tau0", 1.0, "tau0", RELAX_TOL, PRODUCT, _relax_time,
          readings=_relax_time_readings, previous="1/e time",
          words="in about one",
          quote=("Figure~\\ref{v}(d) shows the rapid relaxation of the speed distribution to "
                 "the Maxwell-Boltzmann distribution in about one characteristic time."),
          statistic="delta f(t) of regular and amorphous networks, Gamma in [0.001, 0.2]"),
    Claim("relaxation_gaussian", "Appendix", "Gaussian-speed starts also relax in about one "
          "tau0", 1.0, "tau0", RELAX_TOL, "speeds_gaussian", _relax_time,
          readings=_relax_time_readings, previous="1/e time",
          words="rapidly",
          quote=("Both Fig.~\\ref{gaussian} and Fig.~\\ref{v}(d) show that the initial speed "
                 "distributions rapidly decay to the equilibrium Maxwell-Boltzmann "
                 "distribution in about one characteristic time."),
          statistic="delta f(t) from Gaussian-speed starts, sigma = 10% and 25% of mu"),
]
