"""springflow.compare: product JSONs of two result trees, field by field."""

import json

from springflow.compare import compare, main


def _tree(root, product: dict, report: dict | None = None):
    (root / "results" / "figures").mkdir(parents=True)
    (root / "results" / "figures" / "p.json").write_text(json.dumps(product))
    if report is not None:
        (root / "results" / "report").mkdir(parents=True)
        (root / "results" / "report" / "reproduction.json").write_text(json.dumps(report))


def test_identical_up_to_timing_aliases_and_tree_paths(tmp_path):
    old, new = tmp_path / "old", tmp_path / "new"
    _tree(old, {"cases": [{"name": "regular_7_0", "x": 0.1 + 0.2, "wall_seconds": 3.0,
                           "log": f"{old.resolve()}/results/a/regular_7_0/nve.log"}],
                "modes": {"regular_7_0": 1}}, {"claims": [1.5]})
    _tree(new, {"cases": [{"name": "regular_p7_q0", "x": 0.1 + 0.2, "wall_seconds": 9.0,
                           "log": f"{new.resolve()}/results/a/regular_p7_q0/nve.log"}],
                "modes": {"regular_p7_q0": 1}}, {"claims": [1.5]})
    lines, ok = compare(old, new, {"regular_7_0": "regular_p7_q0"})
    assert ok, lines
    assert "p.json: identical (2 numbers compared bitwise)" in lines
    assert not compare(old, new)[1]  # without the alias map the names differ


def test_a_number_one_ulp_off_is_a_difference(tmp_path, capsys):
    old, new = tmp_path / "old", tmp_path / "new"
    _tree(old, {"x": 0.3, "n": 2, "flag": True})
    _tree(new, {"x": 0.30000000000000004, "n": 2.0, "flag": True, "extra": 1})
    lines, ok = compare(old, new)
    assert not ok
    text = "\n".join(lines)
    assert "/x: 0.3 -> 0.30000000000000004" in text
    assert "/n: 2 -> 2.0" in text  # an int that became a float
    assert "/extra: added" in text
    assert main([str(old), str(new)]) == 1
    assert "products differ" in capsys.readouterr().out


def test_a_missing_product_is_a_difference(tmp_path):
    old, new = tmp_path / "old", tmp_path / "new"
    _tree(old, {"x": 1}, {"claims": []})
    _tree(new, {"x": 1})
    lines, ok = compare(old, new)
    assert not ok and "report/reproduction.json: only in old" in lines
