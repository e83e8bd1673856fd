"""The crumpling dt check: mean collapse times at a larger dt against the reference dt,
judged by two one-sided tests on the ratio of restricted means (pure function) and
configured only in a way that compares like with like."""

import copy

import numpy as np
import pytest
from snakemake.utils import validate

from springflow.analysis.crumpling import dt_equivalence
from springflow.config import check_config, merged_config


def _arm(gamma, t_ref, t_test, window, seeds=True):
    t_ref, t_test = np.asarray(t_ref, float), np.asarray(t_test, float)
    s = [[5, k] for k in range(len(t_ref))] if seeds else None
    return {"gamma": gamma, "window": window,
            "reference": {"times": np.minimum(t_ref, window), "collapsed": t_ref < window,
                          "seeds": s, "dt": 0.02},
            "test": {"times": np.minimum(t_test, window), "collapsed": t_test < window,
                     "seeds": s if seeds else [[6, k] for k in range(len(t_test))],
                     "dt": 0.04}}


def test_identical_arms_are_equivalent_and_paired():
    rng = np.random.default_rng(1)
    t = rng.exponential(300.0, 60)
    out = dt_equivalence([_arm(0.16, t, t, 5000.0)])
    row = out["per_gamma"][0]
    assert row["paired"] and row["ratio"] == pytest.approx(1.0)
    assert row["low"] == pytest.approx(1.0) and row["high"] == pytest.approx(1.0)
    assert row["equivalent"] and out["pooled"]["equivalent"]


def test_a_shift_beyond_the_margin_is_not_equivalent():
    rng = np.random.default_rng(2)
    t = rng.exponential(300.0, 60)
    out = dt_equivalence([_arm(0.16, t, 1.3 * t, 1e5)], margin=0.1)
    assert out["per_gamma"][0]["ratio"] == pytest.approx(1.3)
    assert not out["per_gamma"][0]["equivalent"] and not out["pooled"]["equivalent"]


def test_sample_size_decides_between_equivalent_and_not_shown():
    """Two independent samples of one distribution: 4000 replicas show equivalence at 10%,
    8 cannot (the interval is wider than the margin)."""
    rng = np.random.default_rng(3)
    big = dt_equivalence([_arm(0.16, rng.normal(300, 60, 4000), rng.normal(300, 60, 4000),
                               1e4, seeds=False)])
    small = dt_equivalence([_arm(0.16, rng.exponential(300, 8), rng.exponential(300, 8),
                                 1e4, seeds=False)])
    assert not big["per_gamma"][0]["paired"]
    assert big["pooled"]["equivalent"]
    assert not small["per_gamma"][0]["equivalent"]
    assert small["per_gamma"][0]["high"] - small["per_gamma"][0]["low"] > 0.2


def test_window_bound_gammas_stay_out_of_the_pool():
    """A Gamma where fewer than half collapse is shown but not pooled: there the window,
    not tau_c, sets the restricted mean (ratio near 1 whatever dt does)."""
    rng = np.random.default_rng(4)
    t = rng.exponential(300.0, 60)
    late = np.full(60, 9e9)
    late[:5] = 100.0
    out = dt_equivalence([_arm(0.16, t, t, 2000.0), _arm(0.1, late, late, 2000.0)])
    assert [r["counts"] for r in out["per_gamma"]] == [False, True]
    assert out["pooled"]["gammas"] == [0.16]


def test_censoring_before_the_window_end_is_refused():
    arm = _arm(0.16, [100.0, 200.0], [100.0, 200.0], 1000.0)
    arm["test"]["collapsed"] = np.array([True, False])
    with pytest.raises(ValueError, match="censored before the window"):
        dt_equivalence([arm])


@pytest.mark.parametrize("change,match", [
    (("crumpling", "scenes"), "is one of crumpling.scenes"),
    (("scenes", "crumpling_dt", "duration"), "scenes.crumpling_dt.duration = 999.0 must equal"),
    (("scenes", "crumpling_dt", "seed"), "scenes.crumpling_dt.seed = 6 must equal"),
    (("scenes", "crumpling_dt", "networks"), "none of its networks"),
])
def test_the_check_must_compare_like_with_like(root, change, match):
    cfg = merged_config(root / "config.yaml")
    cfg = copy.deepcopy(cfg)
    value = {"scenes": ["crumpling", "crumpling_dt"], "duration": 999.0, "seed": 6,
             "networks": ["regular_10_0"]}[change[-1]]
    node = cfg
    for k in change[:-1]:
        node = node[k]
    node[change[-1]] = value
    validate(cfg, str(root / "workflow/schemas/config.schema.yaml"))
    with pytest.raises(ValueError, match=match):
        check_config(cfg)
