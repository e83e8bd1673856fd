"""A referee's first look at a figure, as code: what :func:`review` finds is a fault the
products must not ship (``tests/test_figures.py`` and the product runner use it).

- two drawn texts on top of each other (matplotlib's own text extents);
- a legend over data points (:func:`springflow.plotting.legends.data_points`);
- an empty panel, or an empty slot in a panel grid, and a panel that draws no data (only
  reference lines, spans or text);
- data markers outside a panel's axes (hidden by the clip, or drawn over the frame), and
  lines drawn unclipped beyond it;
- error bars of different series drawn over each other (the same x within
  :data:`SAME_X_PX`, overlapping by more than :data:`INTERVAL_OVERLAP` of the shorter);
- two series of one panel told apart by colour alone whose colours are closer than
  :data:`MIN_COLOUR_DISTANCE` (CIE76 Delta E in CIELAB);
- a network's internal name (``regular_p7_q3``) where its human label belongs.
"""

from __future__ import annotations

import itertools
import re

import numpy as np

from .legends import covered, data_points

REFERENCE = "reference"
"""The gid a figure gives a line that draws a prediction or a reference value, not data."""
SAME_X_PX = 2.0
"""Two error bars closer than this (px) horizontally are drawn over each other."""
INTERVAL_OVERLAP = 0.5
"""Error bars of two series at one x may share at most this fraction of the shorter."""
MIN_COLOUR_DISTANCE = 12.0
"""The smallest CIE76 colour difference (Delta E in CIELAB) between two series of one panel
that differ in colour alone: about five just-noticeable differences (2.3 each), what a
reader needs to match a small marker to its legend entry."""


def drawn_texts(fig) -> list[tuple[str, str, object]]:
    """(where, text, window extent) of every text a figure draws: tick labels in view,
    axis labels, offsets, titles, legend entries, annotations, figure texts and legends."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    items = []

    def add(t, where):
        if t is not None and t.get_visible() and t.get_text().strip():
            bb = t.get_window_extent(renderer)
            if bb.width > 0 and bb.height > 0:
                items.append((where, t.get_text(), bb))

    for k, ax in enumerate(fig.axes):
        if not ax.get_visible():
            continue
        if ax.axison and ax.name != "3d":
            for axis in (ax.xaxis, ax.yaxis):
                for tick in axis._update_ticks():  # the ticks drawn (inside the view)
                    add(tick.label1, f"axes {k} tick")
                    add(tick.label2, f"axes {k} tick")
                add(axis.label, f"axes {k} label")
                add(axis.get_offset_text(), f"axes {k} offset")
        for t in (ax.title, ax._left_title, ax._right_title):
            add(t, f"axes {k} title")
        if ax.get_legend() is not None:
            for t in ax.get_legend().get_texts():
                add(t, f"axes {k} legend")
        for t in ax.texts:
            add(t, f"axes {k} text")
    for t in fig.texts:
        add(t, "figure")
    for leg in figure_legends(fig):
        for t in leg.get_texts():
            add(t, "figure legend")
    return items


def figure_legends(fig) -> list:
    """The legends of the figure and of its subfigures."""
    out, todo = [], [fig]
    while todo:
        f = todo.pop()
        out += list(f.legends)
        todo += list(getattr(f, "subfigs", []))
    return out


def overlapping_texts(fig, tolerance: float = 0.5, texts=None) -> list[str]:
    """Pairs of drawn texts (``texts``: :func:`drawn_texts`, if the caller has them) whose
    boxes overlap by more than ``tolerance`` px each way."""
    out = []
    for (wa, ta, ba), (wb, tb, bb) in itertools.combinations(texts or drawn_texts(fig), 2):
        w = min(ba.x1, bb.x1) - max(ba.x0, bb.x0)
        h = min(ba.y1, bb.y1) - max(ba.y0, bb.y0)
        if w > tolerance and h > tolerance:
            out.append(f"{wa} {ta!r} overlaps {wb} {tb!r}")
    return out


def legends_over_data(fig, drawn: bool = False) -> list[str]:
    """Legends (of an axes or of the figure) under which data points of any panel lie
    (``drawn``: the figure is drawn in its final layout already)."""
    if not drawn:
        fig.canvas.draw()
    out = []
    panels = [ax for ax in fig.axes if ax.get_visible() and ax.name != "3d"]
    points = {id(ax): data_points(ax) for ax in panels}
    for k, ax in enumerate(fig.axes):
        leg = ax.get_legend()
        if leg is None or not ax.get_visible():
            continue
        for other in panels:
            n = covered(leg, points[id(other)])
            if n:
                out.append(f"axes {k} legend covers {n} data points of axes "
                           f"{fig.axes.index(other)}")
    for leg in figure_legends(fig):
        for other in panels:
            n = covered(leg, points[id(other)])
            if n:
                out.append(f"figure legend covers {n} data points of axes "
                           f"{fig.axes.index(other)}")
    return out


def _has_content(ax) -> bool:
    return bool(ax.lines or ax.collections or ax.patches or ax.images or ax.texts
                or ax.containers or ax.get_legend() is not None)


def empty_panels(fig) -> list[str]:
    """Visible panels that draw nothing, and slots of a panel grid that no visible panel
    fills (a gap a reader takes for a missing panel)."""
    out = []
    grids = {}
    for k, ax in enumerate(fig.axes):
        if not ax.get_visible() or getattr(ax, "_colorbar", None) is not None:
            continue
        if ax.name != "3d" and not _has_content(ax):
            out.append(f"axes {k} is empty")
        spec = ax.get_subplotspec()
        if spec is None:
            continue  # an inset or a hand-placed axes
        top = spec.get_topmost_subplotspec()
        gs = top.get_gridspec()
        cells = grids.setdefault(id(gs), (gs, set()))[1]
        cells.update(itertools.product(top.rowspan, top.colspan))
    for gs, cells in grids.values():
        nrow, ncol = gs.get_geometry()
        for r in range(nrow):
            gaps = [c for c in range(ncol) if (r, c) not in cells]
            if gaps:
                out.append(f"grid row {r} has empty slots at columns {gaps}")
    return out


def _in_data(artist, ax) -> bool:
    """Whether ``artist`` is drawn in ``ax``'s data coordinates (not an axhline, a span or
    an axes-fraction annotation)."""
    return artist.get_transform() is ax.transData


def _has_marker(line) -> bool:
    return line.get_marker() not in (None, "None", "none", "", " ")


def has_data(ax) -> bool:
    """Whether a panel draws data: a line, marker, scatter, bar, error bar, image, table or
    shaded band in data coordinates (reference lines, spans and texts are not data, nor
    is an artist whose gid is :data:`REFERENCE`: a prediction drawn as a line)."""
    from matplotlib.collections import PathCollection, PolyCollection

    if ax.name == "3d" or ax.images or getattr(ax, "tables", None) or ax.containers:
        return True
    for line in ax.lines:
        xy = line.get_xydata()
        if _in_data(line, ax) and line.get_gid() != REFERENCE and len(xy) and np.isfinite(
                np.asarray(xy, float)).all(axis=1).any():
            return True
    for coll in ax.collections:
        if isinstance(coll, PathCollection) and len(coll.get_offsets()):
            return True
        if isinstance(coll, PolyCollection) and _in_data(coll, ax) and coll.get_paths():
            return True
        if not isinstance(coll, PathCollection | PolyCollection) and coll.get_paths():
            return True
    return any(_in_data(p, ax) for p in ax.patches)


def panels_without_data(fig) -> list[str]:
    """Visible panels with artists but no data (a band or a 'not run' note alone)."""
    return [f"axes {k} draws no data (only reference lines, spans or text)"
            for k, ax in enumerate(fig.axes)
            if ax.get_visible() and getattr(ax, "_colorbar", None) is None
            and _has_content(ax) and not has_data(ax)]


def _label(artist) -> str:
    lab = artist.get_label()
    return "" if lab.startswith("_") else lab


def _outside_of(box, tolerance: float):
    """A function counting the finite points (px) outside ``box`` by more than
    ``tolerance``: (outside, finite)."""
    def outside(xy):
        xy = xy[np.isfinite(xy).all(axis=1)]
        return int(np.sum((xy[:, 0] < box.x0 - tolerance) | (xy[:, 0] > box.x1 + tolerance)
                          | (xy[:, 1] < box.y0 - tolerance)
                          | (xy[:, 1] > box.y1 + tolerance))), len(xy)
    return outside


def markers_outside(fig, tolerance: float = 1.0, drawn: bool = False) -> list[str]:
    """Data markers (of lines and scatters) whose centres lie outside their panel's axes by
    more than ``tolerance`` px, and unclipped lines that leave it (``drawn``: the figure is
    drawn in its final layout, its view limits settled, already)."""
    from matplotlib.collections import PathCollection

    if not drawn:
        fig.canvas.draw()
    out = []
    for k, ax in enumerate(fig.axes):
        if not ax.get_visible() or ax.name == "3d":
            continue
        box = ax.get_window_extent()
        outside = _outside_of(box, tolerance)
        for line in ax.lines:
            if not line.get_visible() or not _in_data(line, ax) or not len(line.get_xydata()):
                continue
            n, total = outside(line.get_transform().transform(line.get_xydata()))
            if n and _has_marker(line):
                out.append(f"axes {k}: {n} of {total} markers of {_label(line)!r} outside the "
                           "axes")
            elif n and not line.get_clip_on():
                out.append(f"axes {k}: line {_label(line)!r} drawn beyond the axes")
        for coll in ax.collections:
            if isinstance(coll, PathCollection) and coll.get_visible() and len(
                    coll.get_offsets()) and coll.get_offset_transform() is ax.transData:
                n, total = outside(ax.transData.transform(np.asarray(coll.get_offsets(),
                                                                     float)))
                if n:
                    out.append(f"axes {k}: {n} of {total} points of {_label(coll)!r} outside "
                               "the axes")
    return out


def _bars(container) -> list[tuple[float, float, float]]:
    """(x, y0, y1) in px of the vertical bars of an errorbar container."""
    out = []
    for coll in container.lines[2] or ():
        for seg in coll.get_segments():
            xy = coll.get_transform().transform(np.asarray(seg, float))
            if len(xy) == 2 and abs(xy[0, 0] - xy[1, 0]) < 0.5 and np.isfinite(xy).all():
                out.append((float(xy[0, 0]), *sorted((float(xy[0, 1]), float(xy[1, 1])))))
    return out


def overlapping_intervals(fig) -> list[str]:
    """Error bars of different series of one panel drawn over each other."""
    from matplotlib.container import ErrorbarContainer

    out = []
    for k, ax in enumerate(fig.axes):
        series = [(c.get_label(), _bars(c)) for c in ax.containers
                  if isinstance(c, ErrorbarContainer)]
        pairs, names = 0, set()
        for (la, a), (lb, b) in itertools.combinations(series, 2):
            n = sum(1 for xa, a0, a1 in a for xb, b0, b1 in b
                    if abs(xa - xb) <= SAME_X_PX
                    and min(a1, b1) - max(a0, b0) > INTERVAL_OVERLAP * min(a1 - a0, b1 - b0) > 0)
            if n:
                pairs += n
                names |= {la, lb}
        if pairs:
            shown = sorted(x for x in names if not x.startswith("_"))
            out.append(f"axes {k}: {pairs} pairs of error bars of {len(names)} series drawn "
                       f"over each other (same x, overlapping by more than "
                       f"{INTERVAL_OVERLAP:.0%}): {', '.join(shown[:3]) or 'unlabelled'}"
                       + (", ..." if len(shown) > 3 else ""))
    return out


def lab(rgb) -> np.ndarray:
    """CIELAB (D65) of an sRGB colour (components in [0, 1])."""
    c = np.asarray(rgb, float)[:3]
    c = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    xyz = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722],
                    [0.0193, 0.1192, 0.9505]]) @ c / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def _style(handle):
    """(colour, everything else that tells it apart: artist kind, marker, line style and
    width, or hatch) of a legend handle; None where it has no one colour."""
    from matplotlib.colors import to_rgba
    from matplotlib.container import Container

    if isinstance(handle, Container):  # an errorbar's data line, a bar chart's first bar
        kids = [c for c in handle.get_children() if c is not None]
        if not kids:
            return None
        handle = kids[0]
    try:
        kind = type(handle).__name__
        if hasattr(handle, "get_color") and hasattr(handle, "get_marker"):
            return to_rgba(handle.get_color()), (kind, handle.get_marker(),
                                                 handle.get_linestyle(),
                                                 round(float(handle.get_linewidth()), 1))
        fc = handle.get_facecolor()
        fc = fc[0] if np.ndim(fc) == 2 and len(fc) else fc
        return to_rgba(fc), (kind, str(handle.get_hatch()) if hasattr(handle, "get_hatch")
                             else None)
    except (ValueError, TypeError, IndexError, AttributeError):
        return None


def close_colours(fig) -> list[str]:
    """Pairs of labelled series of one panel (or legend) that differ in colour alone, by
    less than :data:`MIN_COLOUR_DISTANCE`."""
    out = []
    groups = [(f"axes {k}", ax.get_legend_handles_labels()) for k, ax in enumerate(fig.axes)]
    for leg in figure_legends(fig):
        groups.append(("figure legend", (leg.legend_handles,
                                         [t.get_text() for t in leg.get_texts()])))
    for where, (handles, labels) in groups:
        styles = [(lab_, st) for h, lab_ in zip(handles, labels, strict=False)
                  if (st := _style(h)) is not None]
        for (la, (ca, sa)), (lb, (cb, sb)) in itertools.combinations(styles, 2):
            if la == lb or sa != sb:  # told apart by marker, line, width or kind
                continue
            d = float(np.linalg.norm(lab(ca) - lab(cb)))
            if d < MIN_COLOUR_DISTANCE:
                out.append(f"{where}: {la!r} and {lb!r} differ by colour alone, Delta E "
                           f"{d:.1f} < {MIN_COLOUR_DISTANCE:g}")
    return out


def internal_names(fig, names, texts=None) -> list[str]:
    """Drawn texts (``texts``: :func:`drawn_texts`, if the caller has them) that name a
    network by its config name rather than its label."""
    pattern = re.compile(r"\b(" + "|".join(re.escape(n) for n in sorted(names, key=len,
                                                                       reverse=True)) + r")\b")
    if not names:
        return []
    return [f"{where} {text!r} names network {m.group(1)!r}"
            for where, text, _ in (texts or drawn_texts(fig)) if (m := pattern.search(text))]


GAMMA_WITH_UNIT = re.compile(
    r"(Γ|\\Gamma|Gamma)\$?[^,;.()]{0,24}\(\s*\$?(v_?\{?0\}?|l_?\{?0\}?\s*/\s*(τ|\\tau|tau)_?\{?0\}?)"
    r"(\s*=[^)]*)?\$?\s*\)")
"""Gamma followed within a few characters by a unit in parentheses ("Γ (v0)", "$\\Gamma$
(l0/tau0)", "Gamma (v0 = l0/tau0)"): the paper's Gamma is dimensionless (v = Gamma v0 xi),
so a label or caption that gives it a unit is wrong."""


def gamma_with_unit(fig, texts=None) -> list[str]:
    """Drawn texts and panel captions that give the dimensionless Gamma a unit."""
    from . import panel_captions

    items = [(where, text) for where, text, _ in (texts or drawn_texts(fig))]
    items += [(f"caption {letter}", text) for letter, text in panel_captions(fig)]
    return [f"{where} {text!r} gives the dimensionless Gamma a unit"
            for where, text in items if GAMMA_WITH_UNIT.search(text)]


def review(fig, network_names=()) -> list[str]:
    """Every fault of the kinds above that ``fig`` has (an empty list: none)."""
    texts = drawn_texts(fig)  # one draw for every check
    return (overlapping_texts(fig, texts=texts) + legends_over_data(fig, drawn=True)
            + empty_panels(fig) + panels_without_data(fig) + markers_outside(fig, drawn=True)
            + overlapping_intervals(fig) + close_colours(fig)
            + internal_names(fig, network_names, texts=texts)
            + gamma_with_unit(fig, texts=texts))
