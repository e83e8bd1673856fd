"""springflow.compare: product JSONs of two result trees, field by field."""

import json

import pytest

from springflow.compare import compare, main
from springflow.integrity import write_manifest


def _tree(root, product: dict, report: dict | None = None):
    (root / "results" / "figures").mkdir(parents=True)
    (root / "results" / "figures" / "p.json").write_text(json.dumps(product))
    write_manifest(root / "results" / "figures" / "p.json", [],
                   {"stage": "product", "product": "p"})
    if report is not None:
        (root / "results" / "report").mkdir(parents=True)
        (root / "results" / "report" / "reproduction.json").write_text(json.dumps(report))
        write_manifest(root / "results" / "report" / "reproduction.json", [],
                       {"stage": "report"})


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


def test_results_folders_compare_as_their_workflow_directories(tmp_path):
    old, new = tmp_path / "old", tmp_path / "new"
    _tree(old, {"x": 1}, {"claims": []})
    _tree(new, {"x": 2}, {"claims": []})
    assert not compare(old / "results", new / "results")[1]
    assert compare(old / "results", old)[1]


def test_a_hand_edited_product_is_refused_not_compared(tmp_path, capsys):
    """4416eec compared results/ folders as empty trees ("all products identical") and
    read a hand-edited product as if its job had written it."""
    old, new = tmp_path / "old", tmp_path / "new"
    _tree(old, {"x": 1}, {"claims": []})
    _tree(new, {"x": 1})
    (new / "results" / "figures" / "p.json").write_text(json.dumps({"x": 1.5}))
    assert main([str(old / "results"), str(new / "results")]) == 2
    err = capsys.readouterr().err
    assert "p.json was changed after it was written" in err and "Traceback" not in err


@pytest.mark.parametrize("make, message", [
    (lambda t: None, "no such folder"),
    (lambda t: t.mkdir(), "neither a workflow directory"),
    (lambda t: (t / "results" / "figures").mkdir(parents=True), "no products"),
])
def test_folders_without_products_are_an_error_not_identical(tmp_path, capsys, make,
                                                             message):
    good = tmp_path / "good"
    _tree(good, {"x": 1})
    bad = tmp_path / "bad"
    make(bad)
    for args in ([bad, good], [good, bad], [bad, bad]):
        assert main([str(a) for a in args]) == 2
        err = capsys.readouterr().err
        assert message in err and "identical" not in err and "Traceback" not in err


def test_compare_config_names_a_missing_file(tmp_path, capsys):
    old = tmp_path / "old"
    _tree(old, {"x": 1})
    assert main([str(old), str(old), "--config", str(tmp_path / "nope.yaml")]) == 2
    assert "nope.yaml: no such file or folder" in capsys.readouterr().err
