"""The seed search for stress-free amorphous networks and the study's methods, on real
LAMMPS relaxations of small networks."""

from pathlib import Path

import pytest

from springflow.relax import RelaxStrategy
from springflow.search import SearchFailed, find_stress_free, method_rows

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.lammps


def test_search_finds_the_first_stress_free_seed_and_records_it(tmp_path):
    rec = find_stress_free(50, 3, 60.0, RelaxStrategy(), tmp_path)
    assert rec["seed"] == rec["tried"][-1]["seed"] == 1  # V = 50: stress-free directly
    row = rec["tried"][0]
    assert row["stress_free"] and row["max_strain"] <= 1e-9 and row["cpu_seconds"] > 0


def test_search_fails_clearly_when_no_seed_is_stress_free(tmp_path):
    # V = 200 seed 1 relaxes to a strained minimum from the direct start
    with pytest.raises(SearchFailed, match=r"n = 200 among seeds 1\.\.1 \(1 tried.*raise "
                                           r"stress_free_search.max_seeds"):
        find_stress_free(200, 1, 60.0, RelaxStrategy(), tmp_path)


def test_defect_selection_relaxes_the_fewest_defects_first_within_its_budget(tmp_path):
    rows = method_rows("defect_selected", 100, [1, 2], {"pool": 6}, RelaxStrategy(starts=2),
                       1e-9, tmp_path)
    assert len(rows) == 1  # the budget is spent by the first network
    everything = method_rows("defect_selected", 100, [1, 2], {"pool": 6},
                             RelaxStrategy(starts=2), 1e9, tmp_path)
    assert len(everything) == 6 and all(r["seed"] > 2 for r in everything)
    defects = [r["defects"] for r in everything]
    assert defects == sorted(defects) and rows[0]["seed"] == everything[0]["seed"]
    with pytest.raises(ValueError, match="unknown method 'nope'"):
        method_rows("nope", 100, [1], {}, RelaxStrategy(), 1.0, tmp_path)


def test_continuation_reaches_a_known_stress_free_state_and_finds_the_fold():
    """A network with only the twelve five-fold vertices (regular (3,0), or amorphous V =
    100 seed 1) is carried to every spring at rest length; amorphous V = 100 seed 2, with
    four seven-fold vertices, stops at a fold: sigma_min^2 falls linearly in t to t_f ~
    0.155, one singular value vanishing, its seven-fold stars past a flat angle sum."""
    import numpy as np

    from springflow.continuation import continue_rest_lengths, fold_fit
    from springflow.mesh.regular import regular
    from springflow.search import continuation_row

    m = regular(3, 0)
    r = continue_rest_lengths(m.positions, m.bonds)
    assert r.reached and r.max_strain < 1e-9
    assert continuation_row("continuation", 100, 1)["stress_free"]
    row = continuation_row("continuation", 100, 2)
    assert not row["stress_free"] and row["n7"] == 4
    assert 0.14 < row["path_end"] < 0.17
    f = row["fold"]
    assert f["linear"] and abs(f["t_fold"] - row["path_end"]) < 2e-3
    assert row["sigma_vanishing"] == 1 and row["sigma_smallest"][1] > 0.05
    assert max(row["seven_fold_angle_sum_over_2pi"]) > 1.0
    # the vanishing self-stress is transverse to the path (w . dl/dt != 0): a limit point
    assert row["self_stress_overlap"] > 2 * row["random_overlap"]
    # sigma_min ~ sqrt(t_f - t) near the end: a fold, not a symmetric bifurcation
    assert fold_fit([(0.1, np.sqrt(0.05)), (0.12, np.sqrt(0.03)), (0.14, np.sqrt(0.01))]
                    )["t_fold"] == pytest.approx(0.15)


def test_sparse_continuation_follows_the_dense_one(monkeypatch):
    """The sparse solver (J^T (J J^T)^-1 r by LU; shift-invert Lanczos for sigma) tracks
    the same path as dense least squares and SVD: the same end, singular values and
    positions to round-off, on the V = 100 network whose path ends in a fold."""
    import numpy as np

    from springflow import continuation
    from springflow.mesh.amorphous import amorphous

    m = amorphous(100, 2)
    out = {}
    for dense_max in (10**6, 0):
        monkeypatch.setattr(continuation, "DENSE_MAX_BONDS", dense_max)
        out[dense_max] = continuation.continue_rest_lengths(m.positions, m.bonds)
    d, s = out[10**6], out[0]
    assert s.stop == d.stop == "step below min_step" and s.steps == d.steps
    assert s.t_end == pytest.approx(d.t_end, abs=1e-12)
    assert np.allclose(s.sigma, d.sigma, rtol=1e-8, atol=1e-10)
    assert np.max(np.abs(s.positions - d.positions)) < 1e-8


def test_stress_free_scale_records_only_files_their_manifests_vouch_for(tmp_path, monkeypatch):
    """Two continuation method jobs at V = 100 on seeds 1 and 2 (seed 1 reaches the
    stress-free state, seed 2 ends in a fold): the record counts 1 of 2 with the Wilson
    interval of 1 of 2, one path ended in a fold, and refuses a file altered after its
    job wrote it."""
    import numpy as np

    from springflow import layout
    from springflow.config import merged_config
    from springflow.io import CorruptFile
    from springflow.stages.job import make_job, run
    from springflow.stress_free_scale import METHODS, page_lines, record, targets

    cfg = merged_config(ROOT / "config.yaml")
    cfg["stress_free_study"].update(seeds=[1, 2], method_sizes=[100], cpu_budget_s=60.0)
    monkeypatch.chdir(tmp_path)
    assert targets(cfg) == [layout.METHOD.format(method=m, size=100) for m in METHODS]
    for m in METHODS:
        out = layout.METHOD.format(method=m, size=100)
        run(make_job("method", cfg, {"method": m, "size": 100},
                     workdir=str(tmp_path / f"{m}.work"), output={"json": out}))
    doc = record(tmp_path, cfg)
    row = doc["methods"][0]
    assert (row["method"], row["tried"], row["stress_free_spherical"]) == ("continuation", 2, 1)
    z = 1.959963984540054  # 95% Wilson interval of 1 of 2, from its formula
    centre = (0.5 + z**2 / 4) / (1 + z**2 / 2)
    half = z * np.sqrt(0.125 + z**2 / 16) / (1 + z**2 / 2)
    assert row["spherical_low"] == pytest.approx(centre - half)
    assert row["spherical_high"] == pytest.approx(centre + half)
    assert row["ended_in_fold"] == 1 and row["stops"] == {"reached": 1, "step below min_step": 1}
    assert 0.14 < row["path_end_range"][0] < 0.17 and row["path_end_range"][1] == 1.0
    assert row["self_stress_transverse"]["transverse"] == row["self_stress_transverse"]["of"] == 1
    assert any("| continuation | 100 | 2 | 1 |" in ln for ln in page_lines(doc))
    f = tmp_path / targets(cfg)[1]
    f.write_text(f.read_text().replace('"V": 100', '"V": 101'))
    with pytest.raises(CorruptFile):
        record(tmp_path, cfg)
