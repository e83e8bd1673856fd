"""The seed search for stress-free amorphous networks and the study's methods, on real
LAMMPS relaxations of small networks."""

import pytest

from springflow.relax import RelaxStrategy
from springflow.search import SearchFailed, find_stress_free, method_rows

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
