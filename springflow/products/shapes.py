"""Product ``shapes`` (paper Fig. 1): relaxed shapes, strain, curvature, out-of-plane."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import layout, networks
from ..analysis.modes import ultrasoft_modes
from ..analysis.shape import (
    angle_deficits,
    bond_strain,
    out_of_plane,
    radius_of_gyration,
    spring_energy,
)
from ..defaults import STRESS_FREE_STRAIN
from ..mesh.topology import coordination
from ..records import net_spec
from .base import Product
from .page import label, table
from .tables.shapes import readings  # its table of readings

NAME = "shapes"
CATEGORY = "Geometry"
CAPTION = ('Relaxed lowest-energy shapes (paper Fig. 1): five-fold disclinations red, seven-fold '
           'blue; faces of regular networks coloured by their distance (l0) from the icosahedral '
           'reference triangle. Numbers in shapes.json.')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"max_strain_10_0": 1e-10, "max_strain_7_0": 1e-6, "out_of_plane_7_0": 0.10,
         "disclination_curvature": "pi/3", "total_curvature_deviation": 1.6e-5}
DEFINITION = ("max_strain = max|l - l0|/l0 of the relaxed network; total_curvature = sum "
              "of the angle deficits; out_of_plane: distance of each particle from the plane "
              "of its icosahedral reference triangle (spanned by the five-fold vertices)")


def inputs(config: dict) -> dict[str, list[str]]:
    names = networks.canonical_list(config["shapes"]["networks"], config)
    return {"relax": layout.relaxed_files(names, "relax.json"),
            "mesh": layout.mesh_files(names, "mesh.npz"),
            "data": layout.relaxed_files(names, "minimized.data"),
            "modes": layout.modes_files(names),
            "paths": relax_path_files(config)}


def relax_path_files(config: dict) -> list[str]:
    """One record per (network, relaxation path) of ``shapes.relaxation_paths``."""
    rp = (config.get("shapes") or {}).get("relaxation_paths") or {}
    nets = networks.canonical_list(rp.get("networks") or [], config)
    return [layout.RELAX_PATH.format(network=n, path=layout.path_label(p)) for n in nets
            for p in rp.get("paths") or []]


def relax_path_spec(config: dict, label: str) -> dict | None:
    """The relaxation path of ``shapes.relaxation_paths`` with file label ``label`` (None
    when none has it)."""
    paths = (config.get("shapes") or {}).get("relaxation_paths", {}).get("paths", [])
    return next((p for p in paths if layout.path_label(p) == label), None)


def options(config: dict) -> dict:
    """The averaging windows the ultrasoft-mode counts are stated against: the energy
    ratio's windows and its series scenes' durations."""
    from ..defaults import section

    er = section("energy_ratio", config)
    scenes = config.get("scenes") or {}
    spans = [float(scenes[s]["duration"]) for s in
             [er.get("series_scene"), *(er.get("series_scenes") or [])] if s in scenes]
    return {"windows": sorted({*map(float, er["windows"]), *spans})}


def shape_row(rec: dict, mesh, x: np.ndarray, data_path: str) -> dict:
    """Shape observables of one relaxed network (positions ``x``) and its build ``mesh``."""
    z = coordination(mesh.bonds, mesh.V)
    K = angle_deficits(x, mesh.triangles)
    max_strain = float(np.abs(bond_strain(x, mesh.bonds)).max())
    row = {
        "network": net_spec(rec),
        "name": rec["network"]["name"],
        "V": mesh.V, "E": mesh.E, "F": mesh.F,
        "coordination_histogram": {str(k): int(v) for k, v in
                                   zip(*np.unique(z, return_counts=True), strict=True)},
        "max_strain": max_strain,
        "residual_energy": spring_energy(x, mesh.bonds),
        "stress_free": bool(max_strain <= STRESS_FREE_STRAIN),
        "rg_over_R": radius_of_gyration(x) / radius_of_gyration(mesh.positions),
        "total_curvature": float(K.sum()),
        "total_curvature_over_4pi": float(K.sum() / (4 * np.pi)),
        "disclination_curvature": [float(k) for k in K[z == 5]],
        "curvature_at_disclinations_fraction": float(K[z == 5].sum() / K.sum()),
        "minimizer": rec["minimizer"],
        "iterations": rec["iterations"],
        "reached_dl_c": rec["reached_dl_c"],
        "dl_c": rec["dl_c"],
        "attempts": len(rec["attempts"]),
        "minimized_data": data_path,
        "lammps_version": rec["provenance"]["lammps_version"],
        "config_hash": rec["provenance"]["config_hash"],
        "out_of_plane_max": None, "out_of_plane_mean": None,
    }
    if networks.icosahedral(rec["network"]):
        oop = out_of_plane(x, np.flatnonzero(z == 5))
        row["out_of_plane_max"] = oop.max
        row["out_of_plane_mean"] = oop.mean
    return row


def measure(records: dict, options: dict) -> dict:
    rows, shapes = [], []
    modes = records.get("modes") or [None] * len(records["relax"])
    for r, mesh, data, m in zip(records["relax"], records["mesh"], records["data"], modes,
                                strict=True):
        data_path = str(Path(r.path).with_name("minimized.data")) if r.path else None
        rows.append(shape_row(r, mesh, data.positions, data_path))
        if m is not None:
            rows[-1]["ultrasoft_modes"] = ultrasoft_modes(m["omega2"],
                                                          options.get("windows") or [])
            rows[-1]["zero_modes"] = m.get("zero_modes")
        shapes.append(mesh.with_positions(data.positions))
    paths = [{k: v for k, v in dict(p).items() if k != "provenance"}
             for p in records.get("paths", [])]
    return {"product": NAME, "stress_free_threshold": STRESS_FREE_STRAIN, "networks": rows,
            "relaxation_paths": paths,
            "relaxation_paths_note": "each path: the built network minimized by that "
                                     "minimizer alone (no polish, no multi-start) until "
                                     "max|l - l0| < dl_c or it stops",
            "runs": [r.path for r in records["relax"]] + [p.path for p in
                                                          records.get("paths", [])],
            "_meshes": shapes}


def plot(result: dict):
    from ..plotting.shapes import plot_shapes

    return plot_shapes(result["_meshes"], result["networks"])


def extra_networks(config: dict) -> list[str]:
    """The networks this product builds (beyond the scenes')."""
    return list((config.get("shapes") or {}).get("networks", []))


def check(config: dict) -> None:
    from ..checks import resolve_all

    resolve_all("shapes.networks", extra_networks(config), config)
    rp = (config.get("shapes") or {}).get("relaxation_paths") or {}
    resolve_all("shapes.relaxation_paths.networks", rp.get("networks") or [], config)
    seen: dict[str, int] = {}
    for i, p in enumerate(rp.get("paths") or []):
        lab = layout.path_label(p)
        if lab in seen:
            raise ValueError(
                f"shapes.relaxation_paths.paths[{i}] = {p} is the same relaxation path as "
                f"paths[{seen[lab]}] (label {lab}; stop: spring_deformation is the default): "
                "list each path once")
        seen[lab] = i


def page(data: dict) -> list[str]:
    """Its section of the results page."""
    def slow(r):
        u = r.get("ultrasoft_modes") or []
        return ", ".join(f"{x['count']} (T = {x['window']:g})" for x in u) or "–"

    return ["## Relaxed shapes (`shapes`)", "", *table(
        ["network", "V", "max strain", "stress-free", "out of plane max (l0)",
         "sum of deficits / 4 pi", "modes with omega^2 < 1e-10",
         "modes with omega < 2 pi / T"],
        [[label(r["network"]), r["V"], r["max_strain"], r["stress_free"],
          r["out_of_plane_max"], r["total_curvature_over_4pi"], r.get("zero_modes"),
          slow(r)] for r in data["networks"]])]


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, readings=readings,
                  check=check, page=page, extra_networks=extra_networks,
                  relax_path_spec=relax_path_spec, paper=PAPER)
"""The product (:class:`springflow.products.base.Product`)."""
