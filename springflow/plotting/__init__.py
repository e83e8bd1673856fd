"""Figures. Matplotlib with the Agg backend; one consistent style for every product."""

import matplotlib

matplotlib.use("Agg")

STYLE = {
    "font.size": 9,
    "axes.labelsize": 9,
    "axes.titlesize": 9,
    "legend.fontsize": 8,
    "figure.dpi": 150,
    "savefig.dpi": 150,
}


def save_figure(fig, png: str, pdf: str) -> None:
    """Write a figure as PNG and PDF, each atomically (temporary name, then moved)."""
    from pathlib import Path

    import matplotlib.pyplot as plt

    from ..io import atomic_path

    for path in (png, pdf):
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=Path(path).suffix[1:], dpi=150, bbox_inches="tight")
    plt.close(fig)


def readable_log_axis(axis) -> None:
    """Label a log axis without collisions: decades where it spans two or more, else 1, 2,
    5 per decade; no minor labels (matplotlib labels every minor tick on a short log axis,
    and "2x10^0 3x10^0 ..." run into each other)."""
    import numpy as np
    from matplotlib.ticker import (
        FormatStrFormatter,
        LogFormatterSciNotation,
        LogLocator,
        MaxNLocator,
        NullFormatter,
    )

    lo, hi = sorted(abs(v) for v in axis.get_view_interval())
    decades = np.log10(hi / lo) if lo > 0 else 3.0
    if decades < 0.5:  # less than a factor of 3: a few plain ticks
        axis.set_major_locator(MaxNLocator(3))
        axis.set_major_formatter(FormatStrFormatter("%.2g"))
        axis.set_minor_formatter(NullFormatter())
        return
    subs = (1.0,) if decades >= 2 else (1.0, 2.0, 5.0)
    axis.set_major_locator(LogLocator(base=10, subs=subs))
    axis.set_major_formatter(LogFormatterSciNotation(labelOnlyBase=False))
    axis.set_minor_formatter(NullFormatter())


def dodge(x, i: int, n: int, step: float, log: bool = True):
    """``x`` of series ``i`` of ``n`` that share their x values, shifted so their markers
    and error bars stand side by side: by ``step`` decades (``log``) or ``step`` data
    units, centred on the true x (the caption says so)."""
    import numpy as np

    shift = step * (i - (n - 1) / 2)
    x = np.asarray(x, float)
    return x * 10 ** shift if log else x + shift


DODGE_NOTE = ("series that share an x value are drawn side by side, shifted a little "
              "about it")
"""The caption words of a dodged panel."""


def caption(ax, text: str) -> None:
    """What panel ``ax`` shows, in words, for the product's caption file (symbols defined,
    markers and shading explained); :func:`panel_letters` puts its letter before it."""
    ax._springflow_caption = text


def panel_captions(fig) -> list[tuple[str, str]]:
    """(letter, caption) of every lettered panel, in letter order ("" where a panel has
    none)."""
    out = [(ax.get_title(loc="left"), getattr(ax, "_springflow_caption", ""))
           for ax in fig.axes if ax.get_title(loc="left")]
    return sorted(out)


def panel_letters(fig) -> None:
    """Letter the panels (a), (b), ... in reading order, in each panel's left title slot;
    colorbars, insets and hidden axes are not panels. Removes axes left empty."""
    panels = []
    for ax in list(fig.axes):
        if getattr(ax, "_colorbar", None) is not None or not ax.get_visible():
            continue
        if ax.name != "3d" and not (ax.lines or ax.collections or ax.patches or ax.images
                                    or ax.texts or ax.containers):
            ax.remove()  # an empty panel
            continue
        panels.append(ax)
    fig.canvas.draw()  # the laid-out positions (subfigures place their panels at draw)
    h = fig.bbox.height
    pos = [(ax.get_window_extent().y1 / h, ax.get_window_extent().x0) for ax in panels]
    order = sorted(range(len(panels)), key=lambda i: (-round(pos[i][0], 2), pos[i][1]))
    for k, i in enumerate(order):
        panels[i].set_title(f"({chr(ord('a') + k)})", loc="left", fontweight="bold")


def strain_tag(row: dict) -> str:
    """", stress-free" or ", strained 0.42%" from a row's ``stress_free`` and
    ``max_strain`` (empty when the row has neither)."""
    if "stress_free" not in row:
        return ""
    if row["stress_free"]:
        return ", stress-free"
    return f", strained {100 * row['max_strain']:.2g}%"


def network_title(net: dict, V: int) -> str:
    """A network's label with its size: "(7,0), V = 492", "amorphous, V = 1002"."""
    from ..networks import label

    text = label(net)
    return text if "V =" in text else f"{text}, V = {V}"


LINESTYLES = (("-", "solid"), ("--", "dashed"), (":", "dotted"), ("-.", "dash-dot"))


def family_linestyle(family: str) -> str:
    """The line style of a network family (:data:`springflow.networks.FAMILIES` in order:
    regular solid, amorphous dashed; a new family takes the next style)."""
    from ..networks import FAMILIES

    return LINESTYLES[FAMILIES.index(family) % len(LINESTYLES)][0]


def family_linestyle_key(families) -> str:
    """"solid: regular, dashed: amorphous" for the families drawn."""
    from ..networks import FAMILIES

    return ", ".join(f"{LINESTYLES[FAMILIES.index(f) % len(LINESTYLES)][1]}: {f}"
                     for f in sorted(set(families), key=FAMILIES.index))
