"""The figure review (springflow.plotting.review) on figures with a known answer, and the
legend placement that makes the products pass it."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from springflow.plotting import caption, panel_captions, panel_letters  # noqa: E402
from springflow.plotting.legends import settle_legends  # noqa: E402
from springflow.plotting.review import (  # noqa: E402
    empty_panels,
    internal_names,
    legends_over_data,
    overlapping_texts,
    review,
)


def _clean():
    fig, axes = plt.subplots(1, 2, figsize=(8, 3), constrained_layout=True)
    x = np.linspace(0, 1, 50)
    axes[0].plot(x, x, label="rising")
    axes[1].plot(x, 1 - x, label="falling")
    axes[0].legend(loc="upper left")   # the empty corner above a rising line
    axes[1].legend(loc="upper right")  # ... and above a falling one
    for ax in axes:
        ax.set(xlabel="x", ylabel="y")
    return fig


def test_a_clean_figure_has_no_fault():
    assert review(_clean(), {"regular_p7_q3"}) == []


def test_a_legend_over_a_data_point_is_found_and_moved():
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1], [0, 1], "-", lw=0.5)
    ax.plot([0.95], [0.95], "o", label="a point")
    ax.legend(loc="upper right")
    faults = legends_over_data(fig)
    assert faults and "covers" in faults[0]
    settle_legends(fig)
    assert legends_over_data(fig) == []
    assert ax.get_legend().get_window_extent().overlaps(ax.get_window_extent())


def test_a_legend_with_no_free_corner_goes_under_the_panel():
    """Data everywhere: no corner is free, the legend leaves the axes and the figure grows."""
    fig, ax = plt.subplots(figsize=(4, 3), constrained_layout=True)
    g = np.linspace(0, 1, 40)
    xx, yy = np.meshgrid(g, g)
    ax.plot(xx.ravel(), yy.ravel(), ".", ms=1, label="a grid of points")
    ax.set_xlabel("x")
    ax.legend()
    h = fig.get_size_inches()[1]
    settle_legends(fig)
    assert legends_over_data(fig) == []
    assert fig.get_size_inches()[1] > h
    assert ax.get_legend().get_window_extent().y1 < ax.get_window_extent().y0
    assert overlapping_texts(fig) == []  # under the axis label, not on it


def test_an_empty_panel_and_an_empty_grid_slot_are_found():
    fig, axes = plt.subplots(2, 2)
    for ax in axes.ravel()[:3]:
        ax.plot([0, 1], [0, 1])
    assert any("axes 3 is empty" in f for f in empty_panels(fig))
    panel_letters(fig)  # removes the empty axes: its slot stays empty
    assert empty_panels(fig) == ["grid row 1 has empty slots at columns [1]"]
    fig, axes = plt.subplots(1, 2)
    for ax in axes:
        ax.plot([0, 1], [0, 1])
    assert empty_panels(fig) == []


def test_an_internal_network_name_is_found():
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], label="regular_p7_q3, Γ = 0.1")
    ax.legend(loc="lower right")
    ax.set_title("(7,3), V = 792")
    assert internal_names(fig, {"regular_p7_q3", "amorphous_n200_s1"}) == [
        "axes 0 legend 'regular_p7_q3, Γ = 0.1' names network 'regular_p7_q3'"]
    assert internal_names(fig, {"regular_p7_q"}) == []  # whole names only


def test_overlapping_texts_are_found():
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    ax.text(0.5, 0.5, "one text")
    ax.text(0.52, 0.5, "another text")
    assert overlapping_texts(fig)


@pytest.mark.parametrize("n", [3, 4])
def test_captions_follow_the_panel_letters(n):
    fig, axes = plt.subplots(1, n)
    for k, ax in enumerate(axes):
        ax.plot([0, 1], [0, k])
        caption(ax, f"panel number {k}")
    panel_letters(fig)
    assert panel_captions(fig) == [(f"({chr(97 + k)})", f"panel number {k}")
                                   for k in range(n)]
