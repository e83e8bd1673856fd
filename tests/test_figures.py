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
    REFERENCE,
    close_colours,
    empty_panels,
    gamma_with_unit,
    internal_names,
    legends_over_data,
    markers_outside,
    overlapping_intervals,
    overlapping_texts,
    panels_without_data,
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


def test_markers_outside_the_axes_are_found():
    """A marker beyond the view (hidden by the clip) or drawn unclipped over the frame is a
    fault; a curve that leaves the view, clipped, is not (a zoom)."""
    fig, ax = plt.subplots()
    ax.plot([0, 1, 2], [0, 1, 2], "-")
    ax.set_xlim(0, 1.5)
    assert markers_outside(fig) == []
    ax.plot([0.5, 1.0], [0.5, 5.0], "o", clip_on=False, label="late mean")
    ax.set_ylim(0, 2)
    faults = markers_outside(fig)
    assert faults == ["axes 0: 1 of 2 markers of 'late mean' outside the axes"]
    assert review(fig) == faults
    fig, ax = plt.subplots()
    ax.plot([1, 2], [0.0, 1.0], "^")  # zero on a log axis: a datum nobody sees
    ax.set_yscale("log")
    ax.set_ylim(0.1, 2)
    assert markers_outside(fig)


def test_a_panel_without_data_is_found():
    """Reference lines, spans and a note alone are no data; a prediction drawn as a line is
    marked as a reference (gid) and does not count either."""
    fig, axes = plt.subplots(1, 2)
    axes[0].plot([0, 1], [0, 1], "o")
    axes[1].axhline(1.0)
    axes[1].axvspan(0.2, 0.4)
    axes[1].plot([0, 1], [1.05, 1.05], "--", gid=REFERENCE, label="V/(V - 2)")
    axes[1].text(0.5, 0.5, "no case at Gamma <= 1e-3")
    assert panels_without_data(fig) == ["axes 1 draws no data (only reference lines, spans "
                                        "or text)"]
    axes[1].errorbar([0.5], [1.02], yerr=[0.01], fmt="o")
    assert panels_without_data(fig) == []


def test_error_bars_of_two_series_drawn_over_each_other_are_found():
    """Two series' bars at one x sharing most of their length are a fault; side by side
    (dodged), or overlapping by less than half the shorter, they are not."""
    from springflow.plotting import dodge

    fig, ax = plt.subplots()
    x = np.array([0.1, 0.2, 0.3])
    ax.errorbar(x, [1, 2, 3], yerr=0.5, fmt="o", label="a")
    ax.errorbar(x, [1.1, 2.1, 3.1], yerr=0.5, fmt="s", label="b")
    faults = overlapping_intervals(fig)
    assert len(faults) == 1 and faults[0].startswith("axes 0: 3 pairs of error bars of 2 "
                                                     "series")
    fig, ax = plt.subplots()
    for i, y in enumerate(([1, 2, 3], [1.1, 2.1, 3.1])):
        ax.errorbar(dodge(x, i, 2, 0.01, log=False), y, yerr=0.5, fmt="o", label=f"s{i}")
    assert overlapping_intervals(fig) == []
    fig, ax = plt.subplots()
    ax.errorbar(x, [1, 2, 3], yerr=0.5, fmt="o", label="a")
    ax.errorbar(x, [1.8, 2.8, 3.8], yerr=0.5, fmt="s", label="b")  # 0.2 of 1.0 shared
    assert overlapping_intervals(fig) == []


def test_series_told_apart_by_close_colours_alone_are_found():
    """Two series with one marker and line style whose colours differ by less than the
    stated CIELAB distance are a fault (viridis at 1e-5 and 1e-4 of a 40-step scale);
    another marker, or colours far apart, tell them apart."""
    from matplotlib import cm

    from springflow.plotting.review import MIN_COLOUR_DISTANCE, lab

    assert np.linalg.norm(lab((1, 0, 0)) - lab((0, 0, 1))) > MIN_COLOUR_DISTANCE
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], "o-", color=cm.viridis(0.0), label="Γ = 1e-5")
    ax.plot([0, 1], [1, 0], "o-", color=cm.viridis(1 / 40), label="Γ = 1e-4")
    faults = close_colours(fig)
    assert len(faults) == 1 and "'Γ = 1e-5' and 'Γ = 1e-4' differ by colour alone" in faults[0]
    ax.lines[1].set_marker("s")
    assert close_colours(fig) == []
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], "o-", color="C0", label="a")
    ax.plot([0, 1], [1, 0], "o-", color="C1", label="b")
    assert close_colours(fig) == []


@pytest.mark.parametrize("label", [r"disturbance $\Gamma$ ($v_0$)", "Γ (l0/τ0)",
                                   r"$\Gamma$ (v0 = l0/tau0)", "late ratio against Gamma (v0)"])
def test_a_gamma_given_a_unit_is_found_in_a_label_or_a_caption(label):
    """The paper's Gamma is dimensionless (v = Gamma v0 xi): an axis label or a panel
    caption that gives it a unit is a fault; the same words without the unit are not, nor
    are other quantities in v0."""
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    ax.set(xlabel=label, ylabel="v_p (v0)")
    assert len(gamma_with_unit(fig)) == 1 and "dimensionless" in gamma_with_unit(fig)[0]
    assert any("dimensionless Gamma" in f for f in review(fig))
    ax.set_xlabel("disturbance Γ (dimensionless)")
    assert gamma_with_unit(fig) == []
    caption(ax, f"The late ratio against {label}.")
    ax.set_title("(a)", loc="left")
    assert [f for f in gamma_with_unit(fig) if f.startswith("caption (a)")]
    plt.close(fig)


def test_overlapping_tick_labels_are_found():
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.set_xticks(np.arange(10))
    ax.set_xticklabels([f"label number {k}" for k in range(10)])
    assert any("tick" in f and "overlaps" in f for f in overlapping_texts(fig))


@pytest.mark.parametrize("n", [3, 7, 11, 15])
def test_crumpling_traces_draw_at_most_seven_gammas_told_apart_by_colour(n):
    """Panel (a) of the crumpling figure draws every disturbance when there are at most
    seven and otherwise seven spread over the range, ends included; the colours it gives
    them pass the review's colour distance, which all eleven of the paper config's in one
    scale do not (the fault the reference's figure had)."""
    from springflow.plotting.crumpling import MAX_TRACE_GAMMAS, shown_gammas, trace_colours

    ran = [round(0.1 + 0.01 * k, 2) for k in range(n)]
    shown = shown_gammas(ran)
    assert shown == ran if n <= MAX_TRACE_GAMMAS else (
        len(shown) == MAX_TRACE_GAMMAS and shown[0] == ran[0] and shown[-1] == ran[-1])
    assert shown == sorted(set(shown)) and set(shown) <= set(ran)

    def faults(gammas):
        fig, ax = plt.subplots()
        for g, col in trace_colours(gammas).items():
            ax.plot([0, 1], [g, g], color=col, label=f"Γ = {g:g}")
        out = close_colours(fig)
        plt.close(fig)
        return out

    assert faults(shown) == []
    if n > MAX_TRACE_GAMMAS:
        assert faults(ran) != []
