"""Claims of the paper's Sec. III B: the bound omega_M of the kinetic-energy spectrum and
the breathing-mode frequency omega_g."""

from __future__ import annotations

import math

from ...products.tables.spectra import PERIOD_M, PERIOD_M_RANGE
from ..bands import band
from ..base import Claim, paper, select

PRODUCT = "spectra"
"""The product the claims of this section read."""
REGULAR_7_0 = {"kind": "regular", "p": 7, "q": 0}


CLAIMS = [
    Claim("T_i_rhythm_gamma", "III B", "the T_i rhythm is almost invariant over Gamma",
          1.0, "1 (ratio)", band("almost invariant"), PRODUCT,
          select("T_i_ratio", "median_networks"),
          words="almost invariant",
          quote=("it is almost invariant as the strength of the disturbance is varied by "
                 "several orders of magnitude."),
          statistic="the dominant rhythm of the T_i series, Gamma over several decades"),
    Claim("omega_M_above_two_body", "III B", "omega_M is larger than the two-body E_K "
          "frequency 2 sqrt(2) = 2.8", 2 * math.sqrt(2), "1/tau0", band("larger than"),
          PRODUCT, select("omega_M", "min"),
          words="larger than",
          quote=("Note that $\\omega_M$ is also larger than the eigenfrequency of the "
                 "free-standing system of two identical masses $m$ connected by a spring of "
                 "stiffness $k_0$."),
          statistic="omega_M of every network and Gamma against 2 sqrt(2 k0/m)",
          kind="bound",
          theorem=("for any network omega_max^2 >= 2 k0/m (the Rayleigh quotient of one "
                   "bond's stretch), and the E_K spectrum's top line sits at 2 omega_max, so "
                   "omega_M >= 2 sqrt(2) > sqrt(2): it holds for every network")),
    Claim("omega_M_above_omega_g", "III B", "omega_M is much larger than omega_g", 1.0,
          "1 (ratio)", band("much larger"), PRODUCT,
          select("omega_M_over_omega_g", "min", network=REGULAR_7_0),
          words="much larger",
          quote=("For comparison, $\\omega_M$ is much larger than the frequency of the global "
                 "breathing mode ($\\omega_g$)."),
          statistic="the smallest omega_M over the breathing-mode frequency (ratio above 1)",
          depends_on=("omega_g",), kind="bound",
          theorem=("omega_max^2 >= omega_g^2 (the Rayleigh quotient of the breathing mode "
                   "is at most the largest eigenvalue), and omega_M ~ 2 omega_max, so "
                   "omega_M / omega_g >= 2 for any network")),
    Claim("period_M", "III B", "the period of omega_M is 1.4 +- 0.1 for (7,q) and amorphous "
          "networks", PERIOD_M, "tau0", band("in the range of", value=PERIOD_M_RANGE), PRODUCT,
          select("period_M", "median_networks"), readings=(select("period_M"),),
          previous="every spectrum (the paper's 'in the range'",
          words="in the range of",
          quote=("The period corresponding to the maximum frequency $\\omega_M$ is in the "
                 "range of $1.4\\pm 0.1$."),
          statistic="the range over (7,q) and amorphous networks of identical V, Gamma in "
                    "[1e-6, 0.2]"),
    Claim("omega_M_gamma", "III B", "omega_M is insensitive to Gamma (1e-6 to 0.2)", 1.0,
          "1 (ratio)", band("insensitive"), PRODUCT,
          select("period_gamma_ratio", "median_networks"),
          readings=(select("period_gamma_ratio"),),
          words="insensitive",
          quote=("The value of the maximum frequency is insensitive to the disturbance "
                 "strength $\\Gamma$."),
          statistic="the spectral bound over Gamma = 1e-6 to 0.2"),
    Claim("omega_M_regularity", "III B", "omega_M is independent of regularity", 1.0,
          "1 (ratio)", band("independent"), PRODUCT,
          select("period_regularity_ratio", "median_spectra"),
          words="independent",
          quote=("Here, we emphasize that this dominant frequency is independent of the "
                 "regularity of the spring network"),
          statistic="regular against amorphous networks of identical V"),
    Claim("omega_g", "III B", "breathing-mode frequency omega_g = 0.86 for (7,0)",
          paper(PRODUCT, "omega_g_7_0"),
          "1/tau0", band("= (two figures)"), PRODUCT,
          select("omega_g", "rg_peak", network=REGULAR_7_0),
          readings=(select("omega_g", network=REGULAR_7_0),),
          words="= (two figures)",
          quote=("The resulting eigenfrequency is $\\omega_g=0.86$ for the case of $(7, "
                 "0)$ configuration."),
          statistic="one run of (7,0) from a uniform radial displacement"),
]
