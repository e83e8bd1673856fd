"""The shapes product's readings: counts, strain, out-of-plane deviation, curvature and the
ultrasoft modes of each relaxed network, along each relaxation path and start."""

from __future__ import annotations

import math

import numpy as np

from ... import networks
from . import collect, row


def counts(data: dict, products: dict) -> list[dict]:
    """max |f| (f = 3V - 6 - E) and |V - 10T - 2| over the regular networks; max |f| over
    the amorphous ones (exact counts: uncertainty 0)."""
    reg = [r for r in data["networks"] if networks.family(r["network"]) == "regular"]
    am = [r for r in data["networks"] if networks.family(r["network"]) == "amorphous"]
    out = []
    if reg:
        bad = [3 * r["V"] - 6 - r["E"] for r in reg]
        vt = [r["V"] - 10 * (r["network"]["p"] ** 2 + r["network"]["p"] * r["network"]["q"]
                             + r["network"]["q"] ** 2) - 2 for r in reg]
        out.append(row("counts", "regular", float(max(abs(b) for b in bad + vt)), 0.0,
                       f"max |f| and |V - 10T - 2| over {len(reg)} regular networks",
                       n=len(reg), setup="paper", family="regular"))
    if am:
        study = len((products.get("stress_free_study") or {}).get("networks") or [])
        out.append(row("counts", "amorphous",
                       float(max(abs(3 * r["V"] - 6 - r["E"]) for r in am)), 0.0,
                       f"{len(am)} amorphous networks of shapes ({study} more in the study)",
                       n=len(am), setup="paper", family="amorphous"))
    return out


def relaxed(data: dict, products: dict) -> list[dict]:
    """Per relaxed network: its max strain, out-of-plane maximum (with the modes that make
    it depend on the path), the disclinations' curvature, whether it is stress-free."""
    out = []
    paths = data.get("relaxation_paths") or []
    for r in data["networks"]:
        name = r["name"]
        out.append(row("max_strain", "relaxed", r["max_strain"], None, name, network=name,
                       setup="paper"))
        out.append(row("out_of_plane_max", "relaxed", r["out_of_plane_max"], None,
                       _out_of_plane_how(r, paths), network=name, setup="paper"))
        out.append(row("stress_free", "relaxed", float(bool(r.get("stress_free"))), None,
                       f"{name}: stress-free (every spring at rest length)", network=name))
        if r.get("disclination_curvature"):
            k = np.array(r["disclination_curvature"])
            out.append(row("disclination_curvature", "mean", float(k.mean()), float(k.std()),
                           f"mean (std) over the {len(k)} five-fold vertices of {name}",
                           network=name, n=len(k), setup="paper"))
            out.append(row("total_curvature_deviation", "sum", abs(k.sum() / (4 * math.pi)
                                                                   - 1.0), None,
                           f"{name}: |sum of the {len(k)} disclinations' angle deficits / 4 "
                           "pi - 1| (the paper's sum)", network=name, setup="paper"))
    return out


def _out_of_plane_how(r: dict, paths: list[dict]) -> str:
    """The out-of-plane maximum's definition, with what makes it depend on the path: the
    modes along which the lowest-energy shape is degenerate, and the paths' range."""
    soft = r.get("ultrasoft_modes") or []
    slow = max(soft, key=lambda x: x["window"]) if soft else None
    reach = [x["out_of_plane_max"] for x in paths
             if x["network"] == r["name"] and x.get("out_of_plane_max") is not None]
    spread = (f"; the relaxation paths reach {min(reach):.4g} to {max(reach):.4g}"
              if reach else "")
    modes = ("" if r.get("zero_modes") is None else
             f"; the relaxed shape is degenerate along {r['zero_modes']} modes with "
             "omega^2 < 1e-10" + (f" ({slow['count']} too slow for {slow['window']:g} tau0)"
                                  if slow else "") + ", so the maximum depends on the path")
    return f"{r['name']}: the relaxation's own minimizer{modes}{spread}"


def paths(data: dict, products: dict) -> list[dict]:
    """The max strain and out-of-plane maximum along each relaxation path (steepest
    descent from the built network is the paper's method)."""
    out = []
    for i, r in enumerate(data.get("relaxation_paths") or []):
        soft = ", ".join(f"{v} below {k}" for k, v in r["soft_modes"].items())
        stop = ("stopped on the net force max|F_i|/k0 < dl_c, the paper's 'spring "
                f"deformation corresponding to the maximum force' (reached max|F_i|/k0 = "
                f"{r['max_net_force']:.2g})" if r.get("criterion") == "net_force"
                else "stopped on max|l - l0| < dl_c")
        how = (f"{r['minimizer']} to dl_c = {r['dl_c']:g}, {stop} ({r['iterations']} "
               f"iterations; soft modes: {soft})")
        setup = "paper" if r["minimizer"] == "sd" else "sensitivity"
        for key in ("max_strain", "out_of_plane_max"):
            out.append(row(key, f"path:{i}", r[key], None, how, network=r["network"],
                           setup=setup, unit="l0"))
    return out


def starts(data: dict, products: dict) -> list[dict]:
    """The out-of-plane maximum from the flat-faced twin of a regular network (the same
    points on the icosahedron's faces: every spring at rest length for q = 0, so it relaxes
    to itself) and from starts between the flat faces and the sphere; each row is filed
    under the regular network of the same (p, q)."""
    rows = [r for r in data["networks"] if r["network"].get("kind") in ("flatfaced", "blended")]
    out = []
    for r in sorted(rows, key=lambda r: r["network"].get("b", 0)):
        twin = networks.canonical_name({"kind": "regular", "p": r["network"]["p"],
                                        "q": r["network"]["q"]})
        start = ("the flat-faced start" if r["network"]["kind"] == "flatfaced" else
                 f"the start {r['network']['b']}% of the way from the flat faces to the "
                 "sphere")
        out.append(row("out_of_plane_max", f"start:{r['name']}", r["out_of_plane_max"], None,
                       f"{start} ({r['name']}), relaxed (max strain {r['max_strain']:.1e})",
                       network=twin, unit="l0"))
    return out


def ultrasoft(data: dict, products: dict) -> list[dict]:
    """Per network: the vibrational modes of the relaxed shape too slow for each averaging
    window (omega < 2 pi / window: deforming along them costs almost no energy over it),
    the longest window's count as the primary, and the numerical zero modes."""
    out = []
    for r in data["networks"]:
        soft = r.get("ultrasoft_modes") or []
        if soft:
            u = max(soft, key=lambda x: x["window"])
            out.append(row("ultrasoft_modes", "longest_window", float(u["count"]), None,
                           f"{r['name']}: {u['count']} vibrational modes with omega < 2 pi / "
                           f"{u['window']:g} tau0 (omega^2 < {u['omega2_below']:.2g} k0/m: "
                           "less than one period in the longest averaging window), beyond "
                           f"the six rigid-body modes; {r.get('zero_modes')} with omega^2 < "
                           "1e-10 (the numerical zero)", network=r["name"], setup="paper"))
        longest = max((x["window"] for x in soft), default=None)
        for u in soft:
            out.append(row("ultrasoft_modes", f"window:{u['window']:g}", float(u["count"]),
                           None, f"{r['name']}: modes with omega < 2 pi / {u['window']:g} "
                           "tau0", network=r["name"],
                           setup="paper" if u["window"] == longest else "sensitivity"))
        if r.get("zero_modes") is not None:
            out.append(row("ultrasoft_modes", "zero", float(r["zero_modes"]), None,
                           f"{r['name']}: modes with omega^2 < 1e-10 (f = 0 as a count needs "
                           "none)", network=r["name"]))
    return out


def readings(data: dict, products: dict) -> list[dict]:
    """The shapes product's table of readings (:mod:`springflow.products.tables`)."""
    return collect(data, products, (counts, relaxed, paths, starts, ultrasoft))
