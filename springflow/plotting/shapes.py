"""Relaxed shapes in 3D: disclinations marked, faces coloured by out-of-plane deviation."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import colors
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from .. import networks
from ..analysis.shape import out_of_plane
from ..mesh.base import Mesh
from ..mesh.topology import coordination
from . import STYLE, caption, network_title

DEFECT_COLOURS = {4: "#2ca02c", 5: "#d62728", 7: "#1f77b4", 8: "#17becf"}
DEFECT_LABELS = {4: "4-fold", 5: "5-fold", 7: "7-fold", 8: "8-fold"}


def _title(row: dict) -> str:
    state = "stress-free" if row["stress_free"] else "strained"
    return (f"{network_title(row['network'], row['V'])}\n"
            rf"max$|\ell-\ell_0|/\ell_0$ = {row['max_strain']:.1e} ({state})")


def draw_surface(ax, x: np.ndarray, tri: np.ndarray, face_c: np.ndarray, eye: np.ndarray,
                 cull: bool = True) -> None:
    """Triangles ``tri`` of positions ``x`` (l0) on a 3D axes, lightly shaded towards the
    viewing direction ``eye`` so the surface reads as a solid; ``cull`` hides the faces
    turned away (right for a convex polyhedron, wrong for a crumpled one)."""
    nrm = np.cross(x[tri[:, 1]] - x[tri[:, 0]], x[tri[:, 2]] - x[tri[:, 0]])
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    face_c = np.array(face_c, float)
    face_c[:, :3] *= (0.6 + 0.4 * np.abs(nrm @ eye))[:, None]
    visible = nrm @ eye > -0.05 if cull else np.ones(len(tri), bool)
    ax.add_collection3d(Poly3DCollection(x[tri[visible]], facecolors=face_c[visible],
                                         edgecolors=(0, 0, 0, 0.3), linewidths=0.2))


def plot_shapes(meshes: list[Mesh], rows: list[dict], view=(20.0, 35.0)):
    """One 3D panel per relaxed network.

    Faces of regular networks are coloured by the distance of their particles from the
    icosahedral reference triangle (l0); amorphous networks are grey. Disclinations on the
    visible side are marked: five-fold red, seven-fold blue. Returns the figure.
    """
    plt.rcParams.update(STYLE)
    n = len(meshes)
    ncol = min(n, GRID_COLUMNS)
    nrow = -(-n // ncol)
    fig = plt.figure(figsize=(3.2 * ncol, 3.3 * nrow + 0.7))
    elev, azim = np.radians(view[0]), np.radians(view[1])
    eye = np.array([np.cos(elev) * np.cos(azim), np.cos(elev) * np.sin(azim), np.sin(elev)])
    cmap = plt.get_cmap("viridis")
    oop_max = max([r["out_of_plane_max"] or 0.0 for r in rows] + [1e-12])
    norm = colors.Normalize(0.0, oop_max)
    for k, (mesh, row) in enumerate(zip(meshes, rows, strict=True)):
        _network_panel(fig.add_subplot(nrow, ncol, k + 1, projection="3d"), mesh, row, view,
                       eye, cmap, norm)
    key = {}  # one legend for every panel: each kind of marker once
    for ax in fig.axes:
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            key.setdefault(lab, h)
    if key:
        order = sorted(key, key=lambda lab: (int(lab.split("-")[0]), "behind" in lab))
        fig.legend([key[k] for k in order], order, loc="lower left", ncol=2, frameon=False,
                   bbox_to_anchor=(0.01, 0.0))
    if any(networks.icosahedral(r["network"]) for r in rows):
        sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
        bottom = 0.55 / fig.get_figheight()
        cax = fig.add_axes([0.3, 0.5 * bottom, 0.4, 0.12 / fig.get_figheight()])
        cb = fig.colorbar(sm, cax=cax, orientation="horizontal")
        cb.set_label(r"distance from the icosahedral reference triangle ($\ell_0$)")
    fig.subplots_adjust(left=0.01, right=0.99, top=1 - 0.45 / fig.get_figheight(),
                        bottom=0.75 / fig.get_figheight(), wspace=0.02, hspace=0.15)
    return fig


def _network_panel(ax, mesh: Mesh, row: dict, view, eye, cmap, norm) -> None:
    """One relaxed network, centred: its shaded surface (a regular network's faces
    coloured by their distance from the icosahedral frame, ``norm`` in l0), the frame, and
    its disclinations, those behind the surface open."""
    x = mesh.positions - mesh.positions.mean(axis=0)
    z = coordination(mesh.bonds, mesh.V)
    tri = mesh.triangles
    if networks.icosahedral(row["network"]):
        d = out_of_plane(x, np.flatnonzero(z == 5)).distance
        face_c = cmap(norm(d[tri].mean(axis=1)))
    else:
        face_c = np.tile(colors.to_rgba("0.85"), (len(tri), 1))
    draw_surface(ax, x, tri, face_c, eye)
    if networks.icosahedral(row["network"]):
        icosahedral_frame(ax, x, np.flatnonzero(z == 5), eye)
    outward = x / np.linalg.norm(x, axis=1, keepdims=True)
    front = outward @ eye > 0.1
    for zz, col in DEFECT_COLOURS.items():  # every disclination: behind the surface open
        for sel, face, tag in (((z == zz) & front, col, ""),
                               ((z == zz) & ~front, "none", ", behind")):
            if sel.any():
                ax.scatter(*(1.02 * x[sel]).T, s=14 if face != "none" else 10,
                           facecolors=face, edgecolors=col if face == "none" else "k",
                           linewidths=0.6 if face == "none" else 0.3, depthshade=False,
                           label=DEFECT_LABELS[zz] + tag)
    r = np.abs(x).max()
    ax.set(xlim=(-r, r), ylim=(-r, r), zlim=(-r, r))
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(*view)
    ax.set_axis_off()
    ax.set_title(_title(row))
    caption(ax, f"{network_title(row['network'], row['V'])}, relaxed to its lowest-energy "
                "shape (max strain in the title; stress-free: ≤ 1e-9). "
                + (f"Its start: {row['network']['b']}% of the way from the flat-faced "
                   "shape to the spherical projection. "
                   if row["network"].get("kind") == "blended" else "")
                + ("Faces coloured by their particles' mean distance from the plane of "
                   "the icosahedral reference triangle (colour bar); red lines: the "
                   "edges of those reference triangles between the twelve five-fold "
                   "vertices, on the visible side (the paper's frame). "
                   if networks.icosahedral(row["network"]) else "Faces grey. ")
                + "Disclinations marked by coordination (5-fold red, 7-fold blue); "
                  "those behind the surface open.")


GRID_COLUMNS = 4
"""Panels per row of the shapes figure (a grid, legible at column width)."""


def icosahedral_frame(ax, x: np.ndarray, fives: np.ndarray, eye: np.ndarray) -> None:
    """The 30 edges of the icosahedron spanned by the twelve five-fold vertices ``fives``
    (each joined to its five nearest), red, those facing the viewer ``eye`` only."""
    if len(fives) != 12:
        return
    p = x[fives]
    d = np.linalg.norm(p[:, None] - p[None], axis=-1)
    for i in range(12):
        for j in np.argsort(d[i])[1:6]:
            if j > i:
                mid = (p[i] + p[j]) / 2
                if mid @ eye > 0:
                    seg = 1.01 * np.array([p[i], p[j]])
                    ax.plot(*seg.T, color="r", lw=0.9, zorder=5)
