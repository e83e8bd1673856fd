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
