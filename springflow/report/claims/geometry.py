"""Claims of the paper's Secs. II and III A: counts, stress-free relaxation, strain,
out-of-plane deviation and curvature of the relaxed shapes."""

from __future__ import annotations

import math

from ..bands import band
from ..base import Claim, paper, select

REGULAR_7_0 = {"kind": "regular", "p": 7, "q": 0}
REGULAR_10_0 = {"kind": "regular", "p": 10, "q": 0}

PRODUCT = "shapes"
"""The product the claims of this section read."""
STUDY = "stress_free_study"
"""The stress-free study product (the amorphous networks beyond shapes')."""
STRESS_FREE_7_0 = select("stress_free", "relaxed", network=REGULAR_7_0)
"""A curvature claim is an identity where (7,0) relaxed stress-free: every triangle
equilateral fixes every deficit (pi/3 at a five-fold vertex, 0 elsewhere)."""


def _at(network: dict, observable: str, paths: bool = False) -> dict:
    """The selectors of a claim on one relaxed network's ``observable``: the relaxed
    shape, and (``paths``) the same quantity along each relaxation path and start filed
    under the network."""
    return {"primary": select(observable, "relaxed", network=network),
            "readings": (select(observable, network=network),) if paths else ()}


CLAIMS = [
    Claim("V_and_f", "II, III A", "Caspar-Klug networks have V = 10T + 2 and f = 3V - 6 - E = 0",
          0.0, "count", band("exact"), PRODUCT, select("counts", "regular"), kind="identity",
          words="exact",
          quote=("The number of particles is $V=10T + 2$, where the triangulation number "
                 "$T = p^2 + q^2 + pq$."),
          statistic="exact counts of every regular network built"),
    Claim("f_amorphous", "III A", "f = 0 for any closed triangulation (amorphous networks)",
          0.0, "count", band("exact"), PRODUCT, select("counts", "amorphous"), kind="identity",
          words="exact",
          quote=("By combining Eqs.(\\ref{f})-(\\ref{ef}), we have $f=0$. To conclude, there "
                 "is no floppy mode in the spring network of spherical topology regardless of "
                 "the defect distribution."),
          statistic="exact counts of every amorphous network built"),
    Claim("deforming_costs_energy", "III A", "with no floppy mode, it always costs energy to "
          "deform the lowest-energy network (judged at harmonic order: no vibrational mode "
          "too slow for the averaging windows)", 0.0, "count", band("all"),
          PRODUCT, select("ultrasoft_modes", "longest_window", network=REGULAR_7_0),
          readings=(select("ultrasoft_modes", network=REGULAR_7_0),
                    select("ultrasoft_modes", "window:*", setup="sensitivity"),
                    select("ultrasoft_modes", "zero", setup="sensitivity")),
          exact="a count of Hessian eigenvalues below the window's threshold",
          words="all",
          quote=("The absence of floppy mode indicates that it always costs energy to deform "
                 "a spring network in the lowest-energy state."),
          statistic="the paper's inference from f = 0 (no measurement stated)"),
    Claim("amorphous_stress_free", "III A", "all amorphous networks relax to stress-free "
          "polyhedra (max|l - l0| ~ 1e-10)",
          paper_value=paper(STUDY, "stress_free_fraction"), unit="fraction",
          tolerance=band("all"), product=STUDY,
          primary=(select("stress_free_fraction", "direct_largest_V"),
                   select("stress_free_fraction", "pooled")),
          readings=(select("stress_free_fraction"),),
          previous="every network of the study pooled",
          note="fraction of amorphous networks with max strain <= 1e-9",
          words="all",
          quote=("It is found that all of the lowest-energy amorphous spring networks consist "
                 "of regular triangles, whose sides are equal to the rest length within a "
                 "small numerical tolerance."),
          statistic="all of the amorphous networks relaxed (sample not stated)",
          exact="a count of networks: 'all' is refuted by one counterexample and holds "
                "while none is found"),
    Claim("max_strain_10_0", "III A", "(10,0) relaxes with max spring deformation ~1e-10 l0",
          paper_value=paper(PRODUCT, "max_strain_10_0"), unit="l0",
          tolerance=band("as small as", paper(PRODUCT, "max_strain_10_0")), product=PRODUCT,
          **_at(REGULAR_10_0, "max_strain"),
          words="as small as",
          quote=("The rippled spring network consists of regular triangles; the maximum "
                 "deformation of the springs is as small as $10^{-10}\\ell_0$."),
          statistic="one relaxed (10,0) network", kind="convergence"),
    Claim("max_strain_7_0", "III A", "(7,0) relaxes with max spring deformation ~1e-6 l0 at "
          "dl_c = 1e-7 and below at 1e-10",
          paper_value=paper(PRODUCT, "max_strain_7_0"), unit="l0",
          tolerance=band("as small as", paper(PRODUCT, "max_strain_7_0")), product=PRODUCT,
          **_at(REGULAR_7_0, "max_strain", paths=True),
          words="as small as",
          quote=("In contrast, the maximum deviation of the spring length from the rest "
                 "length is as small as about $10^{-6}\\ell_0$."),
          statistic="one relaxed (7,0) network at dl_c = 1e-7", kind="convergence"),
    Claim("out_of_plane_7_0", "III A", "the largest deviation of (7,0) from its reference "
          "triangles is about 10% of l0",
          paper_value=paper(PRODUCT, "out_of_plane_7_0"), unit="l0",
          tolerance=band("as large as"), product=PRODUCT,
          **_at(REGULAR_7_0, "out_of_plane_max", paths=True),
          exact="one relaxed shape of one network: the minimizer's result, no sampling",
          words="as large as",
          quote=("Quantitative measurement shows that the maximum deviation from the flat "
                 "triangle spanned by the red lines (the reference triangle) is as large as "
                 "$10\\%$ of the rest length of the spring."),
          statistic="the maximum over the particles of one relaxed (7,0) network"),
    Claim("disclination_curvature", "III A", "the Gaussian curvature at each disclination of "
          "(7,0) is very close to pi/3", math.pi / 3, "rad", band("very close to"),
          PRODUCT, select("disclination_curvature", "mean", network=REGULAR_7_0),
          words="very close to",
          quote=("Simulations show that the value of the Gaussian curvature at each "
                 "disclination for the shape in Fig.~\\ref{shape}(b) is very close to "
                 "$\\pi/3$."),
          statistic="each of the 12 disclinations of one relaxed (7,0) network",
          identity_when=STRESS_FREE_7_0),
    Claim("total_curvature", "III A", "the curvature sums to 4 pi within 1.6e-3 %",
          paper_value=paper(PRODUCT, "total_curvature_deviation"), unit="1 (relative)",
          tolerance=band("as small as", paper(PRODUCT, "total_curvature_deviation")),
          product=PRODUCT,
          primary=select("total_curvature_deviation", "sum", network=REGULAR_7_0),
          words="as small as",
          quote=("The summation of these values is very close to $4\\pi$; the relative "
                 "deviation is as small as $1.6\\times 10^{-3}\\%$."),
          statistic="the sum over the 12 disclinations of one relaxed (7,0) network",
          identity_when=STRESS_FREE_7_0),
]
