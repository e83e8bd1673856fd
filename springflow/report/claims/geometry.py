"""Claims of the paper's Secs. II and III A: counts, stress-free relaxation, strain,
out-of-plane deviation and curvature of the relaxed shapes."""

from __future__ import annotations

import math

import numpy as np

from ... import networks
from ..bands import band
from ..base import Claim, Reading, get, paper

REGULAR_7_0 = {"kind": "regular", "p": 7, "q": 0}
REGULAR_10_0 = {"kind": "regular", "p": 10, "q": 0}

PRODUCT = "shapes"
"""The product the claims of this section read."""
STUDY = "stress_free_study"
"""The stress-free study product (the amorphous networks beyond shapes')."""


def _rows(p, name, key="networks"):
    return get(p, name)[key]


def _row(p, name, product=PRODUCT):
    for r in _rows(p, product):
        if r.get("name") == name:
            return r
    return None


def _f_regular(p, c):
    rows = [r for r in _rows(p, PRODUCT) if networks.family(r["network"]) == "regular"]
    bad = [3 * r["V"] - 6 - r["E"] for r in rows]
    vt = [r["V"] - 10 * (r["network"]["p"] ** 2 + r["network"]["p"] * r["network"]["q"]
                         + r["network"]["q"] ** 2) - 2 for r in rows]
    how = f"max |f| and |V - 10T - 2| over {len(rows)} regular networks"
    return float(max(abs(b) for b in bad + vt)), 0.0, how


def _f_amorphous(p, c):
    rows = get(p, STUDY)["networks"]
    shapes = [r for r in _rows(p, PRODUCT) if networks.family(r["network"]) == "amorphous"]
    vals = [3 * r["V"] - 6 - r["E"] for r in shapes]
    how = f"{len(shapes)} amorphous networks of shapes ({len(rows)} more in the study)"
    return float(max(abs(v) for v in vals)), 0.0, how


def _method_rows(p, method):
    return sorted((m for m in get(p, STUDY).get("methods") or []
                   if m["method"] == method and m.get("tried")), key=lambda m: m["V"])


def _stress_free_fraction(p, c):
    """One descent from each built network (the paper relaxes each network once), per V;
    the primary is the largest V of the study, its 95% Wilson interval the uncertainty
    (a quarter of its width)."""
    direct = _method_rows(p, "direct")
    if not direct:  # a study without the per-V method rows: every network pooled
        rows = get(p, STUDY)["networks"]
        k = sum(r["stress_free"] for r in rows)
        return k / len(rows), None, (f"{k} of {len(rows)} amorphous networks, pooled (V = "
                                     f"{sorted({r['V'] for r in rows})})")
    m = direct[-1]
    return m["fraction"], None, (
        f"one descent from each built network at V = {m['V']}: {m['stress_free']} of "
        f"{m['tried']} stress-free (a count: one counterexample refutes 'all'; 95% Wilson "
        f"[{m['low']:.2f}, {m['high']:.2f}] for the fraction)")


def _stress_free_readings(p, c):
    out = []
    for method, what in (("direct", "one descent"), ("multistart", "multi-start")):
        for m in _method_rows(p, method):
            out.append(Reading(f"{what}, V = {m['V']}: {m['stress_free']} of {m['tried']} "
                               "(a count)", m["fraction"], None, c.paper_value,
                               c.tolerance, c.unit,
                               setup="paper" if method == "direct" and m["V"] >= 100
                               else "sensitivity"))
    rows = get(p, STUDY)["networks"]
    if rows:
        k = sum(r["stress_free"] for r in rows)
        out.append(Reading(f"every network of the study pooled (multi-start), {k} of "
                           f"{len(rows)}", k / len(rows), None, c.paper_value, c.tolerance,
                           c.unit))
    return out


def _shape_value(key):
    def f(p, c):
        name = c.network_name
        r = _row(p, name)
        if r is None:
            return None, None, f"{name} not in shapes"
        return r[key], None, name
    return f


def _out_of_plane(p, c):
    """The out-of-plane maximum of the relaxed network, with what makes it depend on the
    path: the modes along which its lowest-energy shape is degenerate (the relaxation paths
    and starts are its readings)."""
    m, u, how = _shape_value("out_of_plane_max")(p, c)
    r = _row(p, c.network_name)
    if r is None or m is None:
        return m, u, how
    soft = r.get("ultrasoft_modes") or []
    slow = max(soft, key=lambda x: x["window"]) if soft else None
    paths = [x["out_of_plane_max"] for x in get(p, PRODUCT).get("relaxation_paths") or []
             if x["network"] == c.network_name and x.get("out_of_plane_max") is not None]
    spread = (f"; the relaxation paths reach {min(paths):.4g} to {max(paths):.4g}"
              if paths else "")
    modes = ("" if r.get("zero_modes") is None else
             f"; the relaxed shape is degenerate along {r['zero_modes']} modes with "
             "omega^2 < 1e-10" + (f" ({slow['count']} too slow for {slow['window']:g} tau0)"
                                  if slow else "") + ", so the maximum depends on the path")
    return m, u, f"{how}: the relaxation's own minimizer{modes}{spread}"


def _disclination_curvature(p, c):
    r = _row(p, c.network_name)
    k = np.array(r["disclination_curvature"])
    return float(k.mean()), float(k.std()), "mean (std) over the 12 five-fold vertices of (7,0)"


def _total_curvature_dev(p, c):
    r = _row(p, c.network_name)
    k = np.array(r["disclination_curvature"])
    return abs(k.sum() / (4 * math.pi) - 1.0), None, (
        "(7,0): |sum of the 12 disclinations' angle deficits / 4 pi - 1| (the paper's sum)")


def _path_readings(key, tol):
    """The claim's quantity along each relaxation path of ``shapes.relaxation_paths``."""
    def f(p, c):
        out = []
        for r in get(p, PRODUCT).get("relaxation_paths") or []:
            if r["network"] != c.network_name:
                continue
            soft = ", ".join(f"{v} below {k}" for k, v in r["soft_modes"].items())
            stop = ("stopped on the net force max|F_i|/k0 < dl_c, the paper's 'spring "
                    f"deformation corresponding to the maximum force' (reached max|F_i|/k0 = "
                    f"{r['max_net_force']:.2g})" if r.get("criterion") == "net_force"
                    else "stopped on max|l - l0| < dl_c")
            out.append(Reading(f"{r['minimizer']} to dl_c = {r['dl_c']:g}, {stop} "
                               f"({r['iterations']} iterations; soft modes: {soft})", r[key],
                               None, c.paper_value, tol, "l0",
                               # steepest descent from the built network: the paper's method
                               setup="paper" if r["minimizer"] == "sd" else "sensitivity"))
        return out
    return f


def _flat_start_readings(key, tol):
    """The claim's quantity along each relaxation path, on the flat-faced twin of its
    network (the same points on the icosahedron's faces: every spring at rest length for
    q = 0, so it relaxes to itself) and on starts between the flat faces and the sphere."""
    paths = _path_readings(key, tol)

    def f(p, c):
        out = paths(p, c)
        rows = [r for r in get(p, PRODUCT)["networks"]
                if r["network"].get("kind") in ("flatfaced", "blended")
                and (r["network"].get("p"), r["network"].get("q"))
                == (c.network.get("p"), c.network.get("q"))]
        for r in sorted(rows, key=lambda r: r["network"].get("b", 0)):
            start = ("the flat-faced start" if r["network"]["kind"] == "flatfaced" else
                     f"the start {r['network']['b']}% of the way from the flat faces to "
                     "the sphere")
            out.append(Reading(f"{start} ({r['name']}), relaxed (max strain "
                               f"{r['max_strain']:.1e})", r[key], None, c.paper_value,
                               tol, "l0"))
        return out
    return f


def _ultrasoft(p, c):
    """The vibrational modes of the relaxed network too slow for the longest averaging
    window (omega < 2 pi / window): at harmonic order, deforming along them costs almost
    no energy over any window the runs average."""
    r = _row(p, c.network_name)
    if r is None or not r.get("ultrasoft_modes"):
        return None, None, "no normal modes of this network in the shapes product"
    u = max(r["ultrasoft_modes"], key=lambda x: x["window"])
    return float(u["count"]), None, (
        f"{c.network_name}: {u['count']} vibrational modes with omega < 2 pi / "
        f"{u['window']:g} tau0 (omega^2 < {u['omega2_below']:.2g} k0/m: less than one period "
        f"in the longest averaging window), beyond the six rigid-body modes; "
        f"{r.get('zero_modes')} with omega^2 < 1e-10 (the numerical zero)")


def _ultrasoft_readings(p, c):
    out = []
    for r in get(p, PRODUCT)["networks"]:
        for u in r.get("ultrasoft_modes") or []:
            out.append(Reading(f"{r['name']}: modes with omega < 2 pi / {u['window']:g} tau0",
                               float(u["count"]), None, c.paper_value, c.tolerance, c.unit,
                               setup="paper" if r["name"] == c.network_name and u[
                                   "window"] == max(x["window"] for x in r[
                                       "ultrasoft_modes"]) else "sensitivity"))
        if r.get("zero_modes") is not None:
            out.append(Reading(f"{r['name']}: modes with omega^2 < 1e-10 (f = 0 as a count "
                               "needs none)", float(r["zero_modes"]), None, c.paper_value,
                               c.tolerance, c.unit))
    return out


def stress_free_identity(p, c):
    """identity where the network is stress-free (every triangle equilateral, so every
    deficit is fixed by the triangles: pi/3 at a five-fold vertex, 0 elsewhere)."""
    r = _row(p, c.network_name)
    return "identity" if r is not None and r.get("stress_free") else "physics"


CLAIMS = [
    Claim("V_and_f", "II, III A", "Caspar-Klug networks have V = 10T + 2 and f = 3V - 6 - E = 0",
          0.0, "count", band("exact"), PRODUCT, _f_regular, kind="identity",
          words="exact",
          quote=("The number of particles is $V=10T + 2$, where the triangulation number "
                 "$T = p^2 + q^2 + pq$."),
          statistic="exact counts of every regular network built"),
    Claim("f_amorphous", "III A", "f = 0 for any closed triangulation (amorphous networks)",
          0.0, "count", band("exact"), PRODUCT, _f_amorphous, kind="identity",
          words="exact",
          quote=("By combining Eqs.(\\ref{f})-(\\ref{ef}), we have $f=0$. To conclude, there "
                 "is no floppy mode in the spring network of spherical topology regardless of "
                 "the defect distribution."),
          statistic="exact counts of every amorphous network built"),
    Claim("deforming_costs_energy", "III A", "with no floppy mode, it always costs energy to "
          "deform the lowest-energy network (judged at harmonic order: no vibrational mode "
          "too slow for the averaging windows)", 0.0, "count", band("all"),
          PRODUCT, _ultrasoft, readings=_ultrasoft_readings, network=REGULAR_7_0,
          exact="a count of Hessian eigenvalues below the window's threshold",
          words="all",
          quote=("The absence of floppy mode indicates that it always costs energy to deform "
                 "a spring network in the lowest-energy state."),
          statistic="the paper's inference from f = 0 (no measurement stated)"),
    Claim("amorphous_stress_free", "III A", "all amorphous networks relax to stress-free "
          "polyhedra (max|l - l0| ~ 1e-10)",
          paper_value=paper(STUDY, "stress_free_fraction"), unit="fraction",
          tolerance=band("all"), product=STUDY, measure=_stress_free_fraction,
          readings=_stress_free_readings, previous="every network of the study pooled",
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
          measure=_shape_value("max_strain"), network=REGULAR_10_0,
          words="as small as",
          quote=("The rippled spring network consists of regular triangles; the maximum "
                 "deformation of the springs is as small as $10^{-10}\\ell_0$."),
          statistic="one relaxed (10,0) network", kind="convergence"),
    Claim("max_strain_7_0", "III A", "(7,0) relaxes with max spring deformation ~1e-6 l0 at "
          "dl_c = 1e-7 and below at 1e-10",
          paper_value=paper(PRODUCT, "max_strain_7_0"), unit="l0",
          tolerance=band("as small as", paper(PRODUCT, "max_strain_7_0")), product=PRODUCT,
          measure=_shape_value("max_strain"), network=REGULAR_7_0,
          readings=_path_readings("max_strain", band("as small as",
                                                     paper(PRODUCT, "max_strain_7_0"))),
          words="as small as",
          quote=("In contrast, the maximum deviation of the spring length from the rest "
                 "length is as small as about $10^{-6}\\ell_0$."),
          statistic="one relaxed (7,0) network at dl_c = 1e-7", kind="convergence"),
    Claim("out_of_plane_7_0", "III A", "the largest deviation of (7,0) from its reference "
          "triangles is about 10% of l0",
          paper_value=paper(PRODUCT, "out_of_plane_7_0"), unit="l0",
          tolerance=band("as large as"), product=PRODUCT,
          measure=_out_of_plane, network=REGULAR_7_0,
          readings=_flat_start_readings("out_of_plane_max", band("as large as")),
          exact="one relaxed shape of one network: the minimizer's result, no sampling",
          words="as large as",
          quote=("Quantitative measurement shows that the maximum deviation from the flat "
                 "triangle spanned by the red lines (the reference triangle) is as large as "
                 "$10\\%$ of the rest length of the spring."),
          statistic="the maximum over the particles of one relaxed (7,0) network"),
    Claim("disclination_curvature", "III A", "the Gaussian curvature at each disclination of "
          "(7,0) is very close to pi/3", math.pi / 3, "rad", band("very close to"),
          PRODUCT, _disclination_curvature, network=REGULAR_7_0,
          words="very close to",
          quote=("Simulations show that the value of the Gaussian curvature at each "
                 "disclination for the shape in Fig.~\\ref{shape}(b) is very close to "
                 "$\\pi/3$."),
          statistic="each of the 12 disclinations of one relaxed (7,0) network",
          kind=stress_free_identity),
    Claim("total_curvature", "III A", "the curvature sums to 4 pi within 1.6e-3 %",
          paper_value=paper(PRODUCT, "total_curvature_deviation"), unit="1 (relative)",
          tolerance=band("as small as", paper(PRODUCT, "total_curvature_deviation")),
          product=PRODUCT, measure=_total_curvature_dev,
          network=REGULAR_7_0,
          words="as small as",
          quote=("The summation of these values is very close to $4\\pi$; the relative "
                 "deviation is as small as $1.6\\times 10^{-3}\\%$."),
          statistic="the sum over the 12 disclinations of one relaxed (7,0) network",
          kind=stress_free_identity),
]
