"""Claims of the paper's Sec. III C on energies: E_K/E_P at late times and the bond-strain
law."""

from __future__ import annotations

from ... import networks
from ..bands import band
from ..base import Claim, Tolerance, select

RATIO_TOL = band("approaches unity")
REGULAR_7_3 = {"kind": "regular", "p": 7, "q": 3}
AMORPHOUS_1000 = {"kind": "amorphous", "n": 1000, "seed": 1}

PRODUCT = "energy_ratio"
"""The product the claims of this section read."""
EXCESS = ("the excess over 1 is, exactly, the virial identity's mean-extension term A plus "
          "its boundary term B (energy_ratio.json virial_identity, measured term by term "
          "from each run's files; the primary's 'how' gives them): a phantom network's "
          "springs stretch on average under the disturbance, and a window shorter than the "
          "slowest mode leaves B; the soft-mode crossover model is a rejected alternative "
          "(its chi^2 among the readings)")


def _paper_ratio(spec: dict) -> float:
    """The paper's late E_K/E_P, V/(V - 2), for the network of ``spec``."""
    V = networks.size(spec)
    return V / (V - 2)


def _ratio(network: dict, gamma: float) -> dict:
    """The selectors of a late-ratio claim: the run of ``network`` at ``gamma`` with no
    momentum removed; every reading of that network and Gamma (each protocol), its
    harmonic regime below ``gamma``, and for an amorphous network the stress-free
    amorphous networks at ``gamma`` (sensitivity readings: another network)."""
    twins = (select("late_ratio", "stress_free_amorphous", gamma=gamma, setup="sensitivity"),)
    return {"primary": select("late_ratio", "late", network=network, gamma=gamma,
                              remove_momentum="none"),
            "readings": (select("late_ratio", network=network, gamma=gamma),
                         select("late_ratio", "harmonic_regime", network=network,
                                below={"gamma": gamma}),
                         *(twins if networks.family(network) == "amorphous" else ()))}


STRAIN_TOL = Tolerance("abs", RATIO_TOL.value / 2)
"""The strain law shares the late ratio's measurement: with energy conserved,
<dl^2>/((V/2E) Gamma^2) = 2 (E0'/E0) / (1 + E_K/E_P), whose slope in E_K/E_P is -1/2 near
1, so the E_K/E_P claims' band of 0.01 is 0.005 on the strain ratio (4416eec judged it
with 0.05: a band of 0.10 on the same E_K/E_P)."""

QUOTE = ("It is found that the ratio $E_K/E_P$ approaches unity in the long run "
         "(typically $t > 10$), regardless of the disturbance strength, the regularity "
         "and the size of the spring networks.")
STATISTIC = "E_K/E_P in time of one run each (Fig. 4), against V/(V - 2) (Eq. therm)"

CLAIMS = [
    Claim("ek_ep_regardless", "III C", "E_K/E_P approaches unity for t > 10 regardless of "
          "Gamma, regularity and size", 1.0, "1 (ratio)", RATIO_TOL, PRODUCT,
          select("late_ratio", "farthest_from_1"), words="approaches unity", quote=QUOTE,
          statistic="E_K/E_P curves of regular and amorphous networks of several sizes and "
                    "Gamma",
          depends_on=("ek_ep_regular", "ek_ep_amorphous")),
    Claim("ek_ep_regular", "III C", "E_K/E_P -> V/(V - 2) at late times, (7,3), Gamma = 0.01",
          _paper_ratio(REGULAR_7_3), "1 (ratio)", RATIO_TOL, PRODUCT, note=EXCESS,
          **_ratio(REGULAR_7_3, 0.01), words="approaches unity", quote=QUOTE,
          statistic=STATISTIC),
    Claim("ek_ep_amorphous", "III C", "E_K/E_P -> V/(V - 2), amorphous V = 1000, Gamma = 0.1",
          _paper_ratio(AMORPHOUS_1000), "1 (ratio)", RATIO_TOL, PRODUCT, note=EXCESS,
          **_ratio(AMORPHOUS_1000, 0.1), words="approaches unity", quote=QUOTE,
          statistic=STATISTIC),
    Claim("strain_law", "III C", "<dl^2>/l0^2 = (V/2E) Gamma^2 ~ Gamma^2/6", 1.0,
          "1 (ratio)", STRAIN_TOL, PRODUCT, select("strain_ratio", "pooled"),
          "measured/predicted ratio", readings=(select("strain_ratio"),),
          depends_on=("ek_ep_regular", "ek_ep_amorphous"),
          words="approaches unity",
          quote=("Equation~(\\ref{ell}) establishes the relation between the mean squared "
                 "bond strain and the disturbance strength $\\Gamma$ for the system in "
                 "equilibrium."),
          statistic="<dl^2>/l0^2 = (V/2E) Gamma^2 in equilibrium"),
]
