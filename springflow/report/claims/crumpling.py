"""Claims of the paper's Sec. III C on crumpling: the collapse time tau_c of (7,0), the
critical strength Gamma_c of each family and the critical bond strain."""

from __future__ import annotations

import math

from ..bands import band
from ..base import Claim, Tolerance, paper, select

REGULAR_7_0 = {"kind": "regular", "p": 7, "q": 0}
TAU_C_TOLERANCE = band("about")
STRAIN_TOLERANCE = band("= (two figures)")

PRODUCT = "crumpling"
"""The product the claims of this section read."""

SIZE_SLOPE_BAND = math.log(1 + band("almost unaffected").value) / math.log(3)
"""'almost unaffected by the system size': the words' band on a ratio (a quarter) as a
slope of log tau_c on log V over the factor of about 3 in V the families span:
|slope| <= log(1.25)/log(3) = 0.20."""


def _tau_c(gamma: float) -> dict:
    """The selectors of a tau_c claim of (7,0) at ``gamma``: the paper's mean duration (a
    Kaplan-Meier median for a product without the per-threshold readings), and every
    other reading of the same case."""
    at = {"network": REGULAR_7_0, "gamma": gamma}
    return {"primary": (select("tau_c", "mean_duration", **at),
                        select("tau_c", "km_median", **at)),
            "readings": (select("tau_c", **at),)}


def _critical_strain(family: str) -> dict:
    return {"primary": (select("critical_strain", "divergence", family=family),
                        select("critical_strain", "half_collapsed", family=family)),
            "readings": (select("critical_strain", family=family),)}


TAU_C_QUOTE = ("As $\\Gamma$ is increased from $0.13$ to $0.16$, the value for $\\tau_c$ "
               "decreases from $1500$ to $300$.")
TAU_C_STATISTIC = ("mean and standard deviation of 60 runs of \"the duration of the collapse "
                   "process\"")
STRAIN_QUOTE = ("we obtain the critical values: $\\sqrt{\\langle \\Delta \\ell^2 "
                "\\rangle_c}/\\ell_0 \\approx 4\\%$ and $4.8\\%$ for amorphous and regular "
                "spring networks, respectively.")

CLAIMS = [
    Claim("tau_c_size", "III C", "the collapse time is almost unaffected by the system size",
          0.0, "1 (slope of log tau_c on log V)", Tolerance("abs", SIZE_SLOPE_BAND), PRODUCT,
          select("tau_c_size", "slope_farthest"), readings=(select("tau_c_size"),),
          previous="the largest over the smallest mean tau_c of the regular networks",
          words="almost unaffected",
          quote="The collapse time is almost unaffected by the system size.",
          statistic="tau_c(Gamma) curves of networks of several V, 60 runs each",
          depends_on=("tau_c_013", "tau_c_016")),
    Claim("tau_c_013", "III C", "collapse time of (7,0) at Gamma = 0.13 is about 1500",
          paper_value=paper(PRODUCT, "tau_c_7_0", "0.13"), unit="tau0",
          tolerance=TAU_C_TOLERANCE, product=PRODUCT, **_tau_c(0.13),
          words="read off a figure", quote=TAU_C_QUOTE, statistic=TAU_C_STATISTIC,
          previous="the first time R_g^2/R^2 < 0.5: Kaplan-Meier median"),
    Claim("tau_c_016", "III C", "collapse time of (7,0) at Gamma = 0.16 is about 300",
          paper_value=paper(PRODUCT, "tau_c_7_0", "0.16"), unit="tau0",
          tolerance=TAU_C_TOLERANCE, product=PRODUCT, **_tau_c(0.16),
          words="read off a figure", quote=TAU_C_QUOTE, statistic=TAU_C_STATISTIC,
          previous="the first time R_g^2/R^2 < 0.5: Kaplan-Meier median"),
    Claim("gamma_c_ratio", "III C", "Gamma_c of regular networks is 20% larger than of "
          "amorphous ones", paper_value=paper(PRODUCT, "gamma_c_regular_over_amorphous"),
          unit="1 (ratio)", tolerance=band("larger by"), product=PRODUCT,
          primary=(select("gamma_c_ratio", "divergence"),
                   select("gamma_c_ratio", "half_collapsed")),
          readings=(select("gamma_c_ratio"),),
          words="larger by",
          quote=("$\\Gamma_c$ for regular spring networks is larger by $20\\%$ compared with "
                 "that for amorphous spring networks."),
          statistic="where tau_c(Gamma) diverges (the red vertical lines), networks of "
                    "identical V",
          previous="half of the family's replicas collapsed within the window"),
    Claim("critical_strain_amorphous", "III C", "critical rms bond strain ~4% (amorphous)",
          0.04, "1 (strain)", STRAIN_TOLERANCE, PRODUCT, **_critical_strain("amorphous"),
          depends_on=("gamma_c_ratio",), words="= (two figures)", quote=STRAIN_QUOTE,
          statistic="sqrt(1/6) Gamma_c (Eq. ell)"),
    Claim("critical_strain_regular", "III C", "critical rms bond strain ~4.8% (regular)",
          0.048, "1 (strain)", STRAIN_TOLERANCE, PRODUCT, **_critical_strain("regular"),
          depends_on=("gamma_c_ratio",), words="= (two figures)", quote=STRAIN_QUOTE,
          statistic="sqrt(1/6) Gamma_c (Eq. ell)"),
]
