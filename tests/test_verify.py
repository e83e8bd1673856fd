"""springflow.verify on trees that are not what they seem: entries that leave the tree,
malformed manifests, an empty folder (reliability issue #37 cases 6, 8, 11)."""

import json
import os
import subprocess
import sys

import pytest

from springflow.integrity import manifest_of, write_manifest
from springflow.verify import main, verify_tree


def _tree(tmp_path):
    res = tmp_path / "results"
    (res / "figures").mkdir(parents=True)
    rec = res / "figures" / "p.json"
    rec.write_text("{}\n")
    write_manifest(rec, [], {"stage": "product", "product": "p"})
    return res, rec


def _rewrite(rec, fn):
    m = manifest_of(rec)
    data = json.loads(m.read_text())
    fn(data)
    m.write_text(json.dumps(data))


def test_a_clean_tree_matches(tmp_path, capsys):
    res, _ = _tree(tmp_path)
    assert main([str(res)]) == 0
    assert "1 files match" in capsys.readouterr().out
    assert main([str(tmp_path)]) == 0  # the workflow directory holding results/


@pytest.mark.parametrize("entry", ["/etc/hostname", "../../../../../../etc/hostname",
                                   "../outside.txt"])
def test_an_entry_outside_the_tree_is_refused_not_followed(tmp_path, entry):
    """4416eec followed such entries: "3 files match their manifests" for /etc/hostname."""
    res, rec = _tree(tmp_path)
    target = tmp_path / "outside.txt"
    target.write_text("x\n")
    from springflow.io import sha256

    real = target if entry == "../outside.txt" else "/etc/hostname"
    if not os.path.exists(real):
        pytest.skip("no /etc/hostname here")
    _rewrite(rec, lambda d: d["files"].update(
        {entry: {"sha256": sha256(real), "bytes": os.path.getsize(real)}}))
    if entry == "../outside.txt":  # relative to results/figures: results/outside.txt
        _rewrite(rec, lambda d: d["files"].update(
            {"../../outside.txt": d["files"].pop(entry)}))
    checked, problems = verify_tree(res)
    assert checked == 1
    assert len(problems) == 1 and "points outside the tree" in problems[0], problems


def test_a_link_out_of_the_tree_is_refused(tmp_path):
    res, rec = _tree(tmp_path)
    (tmp_path / "secret.txt").write_text("s\n")
    (res / "figures" / "link.txt").symlink_to(tmp_path / "secret.txt")
    from springflow.io import sha256

    _rewrite(rec, lambda d: d["files"].update(
        {"link.txt": {"sha256": sha256(tmp_path / "secret.txt"), "bytes": 2}}))
    _, problems = verify_tree(res)
    assert any("'link.txt' points outside the tree" in p for p in problems), problems


@pytest.mark.parametrize("edit", [
    lambda d: d["files"].update({"x": "deadbeef"}),          # a string file entry
    lambda d: d.update(identity=["product"]),                # a list identity
    lambda d: d.update(record=7),
    lambda d: d.update(inputs=["x"]),
    lambda d: d["files"].update({"y": {"sha256": 1, "bytes": "2"}}),
])
def test_a_malformed_manifest_is_a_problem_line_not_a_traceback(tmp_path, edit, capsys):
    res, rec = _tree(tmp_path)
    _rewrite(rec, edit)
    assert main([str(res)]) == 1
    out = capsys.readouterr().out
    assert "not a manifest springflow wrote" in out, out


@pytest.mark.parametrize("make, message", [
    (lambda p: p.mkdir(), "no manifest"),
    (lambda p: None, "no such results folder"),
])
def test_a_folder_that_is_not_a_results_tree_is_an_error(tmp_path, make, message):
    """4416eec printed "0 files match" and exited 0 for an empty folder."""
    target = tmp_path / "empty"
    make(target)
    proc = subprocess.run([sys.executable, "-m", "springflow.verify", str(target)],
                          capture_output=True, text=True)
    assert proc.returncode == 2, proc.stdout
    assert message in proc.stderr and "Traceback" not in proc.stderr
    assert "match" not in proc.stdout
