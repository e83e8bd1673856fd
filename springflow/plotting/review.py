"""A referee's first look at a figure, as code: what :func:`review` finds is a fault the
products must not ship (``tests/test_figures.py`` and the product runner use it).

- two drawn texts on top of each other (matplotlib's own text extents);
- a legend over data points (:func:`springflow.plotting.legends.data_points`);
- an empty panel, or an empty slot in a panel grid;
- a network's internal name (``regular_p7_q3``) where its human label belongs.
"""

from __future__ import annotations

import itertools
import re

from .legends import covered, data_points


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


def internal_names(fig, names, texts=None) -> list[str]:
    """Drawn texts (``texts``: :func:`drawn_texts`, if the caller has them) that name a
    network by its config name rather than its label."""
    pattern = re.compile(r"\b(" + "|".join(re.escape(n) for n in sorted(names, key=len,
                                                                       reverse=True)) + r")\b")
    if not names:
        return []
    return [f"{where} {text!r} names network {m.group(1)!r}"
            for where, text, _ in (texts or drawn_texts(fig)) if (m := pattern.search(text))]


def review(fig, network_names=()) -> list[str]:
    """Every fault of the kinds above that ``fig`` has (an empty list: none)."""
    texts = drawn_texts(fig)  # one draw for every check
    return (overlapping_texts(fig, texts=texts) + legends_over_data(fig, drawn=True)
            + empty_panels(fig) + internal_names(fig, network_names, texts=texts))
