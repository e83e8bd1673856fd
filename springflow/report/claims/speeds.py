"""Claims of the paper's Sec. III D and Appendix: the most probable speed and the
relaxation of the speed distribution to Maxwell-Boltzmann."""

from __future__ import annotations

from ...products.tables.speeds import PAPER_VP
from ..bands import band
from ..base import Claim, select

VP_GAMMA = 0.1
"""The Gamma of the paper's v_p values."""
RELAX_TOL = band("in about one")

PRODUCT = "speeds"
"""The product the claims of Sec. III D read (the Appendix's: ``speeds_gaussian``)."""


RELAXATION = {"primary": select("relaxation_time", "completion_median"),
              "readings": (select("relaxation_time"),)}
"""The selectors of a relaxation claim (the claim's product: speeds or speeds_gaussian)."""


CLAIMS = [
    Claim("relaxation_insensitive", "III D", "the relaxation time is insensitive to Gamma and "
          "to regularity", 1.0, "1 (ratio)", band("insensitive"), PRODUCT,
          select("relaxation_spread", "max_over_min"),
          words="insensitive",
          quote=("indicates that the relaxation time $\\tau_{r}$ is insensitive to the "
                 "disturbance strength $\\Gamma$ and the regularity of the spring network."),
          statistic="the coincidence of the delta_f curves of regular and amorphous networks, "
                    "Gamma in [0.001, 0.2]",
          depends_on=("relaxation_uniform",)),
    Claim("v_p", "III D", "v_p = 15.99 on (10,0) at Gamma = 0.1", PAPER_VP["regular"],
          "v0 = l0/tau0", band("= (four figures)"), PRODUCT,
          select("v_p", "fit", family="regular", gamma=VP_GAMMA),
          "the paper states no unit for v_p",
          not_comparable="the paper's 15.99 has no unit, and no unit of this study (l0/tau0 "
          "at Gamma = 0.1 gives v_p ~ 0.06) makes it comparable; the readings compare the "
          "unit-free quantities its statements imply",
          readings=(select("v_p", "over_equipartition", gamma=VP_GAMMA),
                    select("v_p", "regular_over_amorphous", gamma=VP_GAMMA)),
          words="= (four figures)",
          quote=("$v_p=15.99$ and $15.96$ in Figs.~\\ref{v}(b) and \\ref{v}(c), "
                 "respectively."),
          statistic="a Maxwell-Boltzmann fit of the late speed distribution, Gamma = 0.1"),
    Claim("relaxation_uniform", "III D", "the speed distribution relaxes to Maxwell-Boltzmann "
          "in about one tau0", 1.0, "tau0", RELAX_TOL, PRODUCT, **RELAXATION, previous="1/e time",
          words="in about one",
          quote=("Figure~\\ref{v}(d) shows the rapid relaxation of the speed distribution to "
                 "the Maxwell-Boltzmann distribution in about one characteristic time."),
          statistic="delta f(t) of regular and amorphous networks, Gamma in [0.001, 0.2]"),
    Claim("relaxation_gaussian", "Appendix", "Gaussian-speed starts also relax in about one "
          "tau0", 1.0, "tau0", RELAX_TOL, "speeds_gaussian", **RELAXATION, previous="1/e time",
          words="rapidly",
          quote=("Both Fig.~\\ref{gaussian} and Fig.~\\ref{v}(d) show that the initial speed "
                 "distributions rapidly decay to the equilibrium Maxwell-Boltzmann "
                 "distribution in about one characteristic time."),
          statistic="delta f(t) from Gaussian-speed starts, sigma = 10% and 25% of mu"),
]
