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
