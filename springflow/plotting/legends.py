"""Legends that cover no data: each axes' legend is moved to a corner of its panel that no
drawn point falls under, or under the panel (the figure growing by the legend's height)
when every corner covers some."""

from __future__ import annotations

import numpy as np

INSIDE = ("upper right", "upper left", "lower left", "lower right", "center right",
          "center left", "lower center", "upper center")


def data_points(ax) -> np.ndarray:
    """Display coordinates (px) of what ``ax`` draws as data: line vertices and points
    along their segments (every ~3 px), scatter and errorbar points and bar tops, inside
    the axes (spans and shaded bands are backgrounds, not data)."""
    from matplotlib.collections import LineCollection, PathCollection
    from matplotlib.container import BarContainer

    pts = []

    def along(xy):
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if len(xy) < 2:
            return xy
        seg = np.diff(xy, axis=0)
        n = np.clip(np.ceil(np.hypot(*seg.T) / 3.0).astype(int), 1, 400)
        parts = [xy[:-1][k] + seg[k] * np.linspace(0, 1, n[k], endpoint=False)[:, None]
                 for k in range(len(seg))]
        return np.vstack(parts + [xy[-1:]])

    for line in ax.lines:
        if not line.get_visible() or len(line.get_xydata()) == 0:
            continue
        xy = line.get_transform().transform(line.get_xydata())
        pts.append(along(xy) if line.get_linestyle() not in ("None", "none", "", " ")
                   else xy)
    for coll in ax.collections:
        if not coll.get_visible():
            continue
        if isinstance(coll, LineCollection):
            for seg in coll.get_segments():
                if len(seg):
                    pts.append(along(coll.get_transform().transform(seg)))
        elif isinstance(coll, PathCollection) and len(coll.get_offsets()):
            pts.append(coll.get_offset_transform().transform(coll.get_offsets()))
    for cont in ax.containers:
        if isinstance(cont, BarContainer):
            for p in cont.patches:
                bb = p.get_window_extent()
                pts.append(np.array([[bb.x0, bb.y1], [(bb.x0 + bb.x1) / 2, bb.y1],
                                     [bb.x1, bb.y1]]))
    if not pts:
        return np.empty((0, 2))
    xy = np.vstack(pts)
    box = ax.get_window_extent()
    inside = ((xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1)
              & (xy[:, 1] >= box.y0) & (xy[:, 1] <= box.y1))
    return xy[inside]


def covered(legend, points: np.ndarray, pad: float = 1.0) -> int:
    """How many of ``points`` (px) lie under ``legend``'s box (shrunk by ``pad`` px)."""
    bb = legend.get_window_extent()
    return int(np.sum((points[:, 0] > bb.x0 + pad) & (points[:, 0] < bb.x1 - pad)
                      & (points[:, 1] > bb.y0 + pad) & (points[:, 1] < bb.y1 - pad)))


def _inside(legend, ax) -> bool:
    bb, box = legend.get_window_extent(), ax.get_window_extent()
    return bb.x0 >= box.x0 - 1 and bb.x1 <= box.x1 + 1 and bb.y0 >= box.y0 - 1 \
        and bb.y1 <= box.y1 + 1


def _below(fig, ax, leg) -> None:
    """Put ``leg`` under ``ax``'s tick and axis labels and grow the figure by its height."""
    renderer = fig.canvas.get_renderer()
    leg.set_visible(False)
    low = ax.get_tightbbox(renderer).y0
    leg.set_visible(True)
    box = ax.get_window_extent()
    y = (low - box.y0) / box.height - 0.02
    leg.set_loc("upper center")
    leg.set_bbox_to_anchor((0.5, y), transform=ax.transAxes)
    w, h = fig.get_size_inches()
    fig.set_size_inches(w, h + leg.get_window_extent(renderer).height / fig.dpi + 0.1)


def settle_legends(fig, passes: int = 4) -> None:
    """Move every axes legend off the data: the first corner (:data:`INSIDE`) under which
    no data point lies, else under the panel. Repeats until the layout is stable (moving
    one legend out resizes the panels of a constrained layout)."""
    for _ in range(passes):
        fig.canvas.draw()
        moved = False
        for ax in fig.axes:
            leg = ax.get_legend()
            if leg is None or ax.name == "3d" or not _inside(leg, ax):
                continue
            pts = data_points(ax)
            if covered(leg, pts) == 0:
                continue
            moved = True
            for loc in INSIDE:
                leg.set_loc(loc)
                leg.set_bbox_to_anchor(None)
                if covered(leg, pts) == 0:  # the box is laid out at its new place
                    break
            else:
                _below(fig, ax, leg)
        if not moved:
            return
    fig.canvas.draw()
