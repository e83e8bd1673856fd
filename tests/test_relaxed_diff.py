"""benchmarks/relaxed_diff.py reads two runs' relaxation files and finds what moved."""

import importlib.util
import json

import numpy as np
import pytest

from springflow.lammps.datafile import write_data


@pytest.fixture
def rd(root):
    spec = importlib.util.spec_from_file_location("relaxed_diff",
                                                  root / "benchmarks" / "relaxed_diff.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _run(base, name, x, attempt, strain, stop, seconds):
    d = base / "results" / "relaxed" / name
    d.mkdir(parents=True)
    write_data(d / "minimized.data", x, np.array([[0, 1], [1, 2], [0, 2]]))
    rec = {"V": len(x), "reached_dl_c": False, "force_free": True, "stress_free": False,
           "best_attempt": attempt, "max_strain": strain,
           "strategy": {"force_free_below": 1e-13} if stop else {}}
    (d / "relax.json").write_text(json.dumps(rec))
    b = base / "results" / "benchmarks" / "minimize"
    b.mkdir(parents=True, exist_ok=True)
    (b / f"{name}.tsv").write_text(f"s\th:m:s\n{seconds}\t0:00:01\n")


def test_relaxed_diff_reports_displacement_attempt_and_wall(rd, tmp_path, capsys):
    x = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    old, new = tmp_path / "old", tmp_path / "new"
    _run(old, "a", x, 3, 0.01, False, 4.0)
    _run(new, "a", x + [[0, 0, 2e-6], [0, 0, 0], [0, 0, 0]], 3, 0.0100001, True, 1.5)
    _run(old, "b", x, 1, 0.02, False, 2.0)
    _run(new, "b", x, 1, 0.02, True, 1.0)
    seconds = (rd.calibration(old / "results"), rd.calibration(new / "results"))
    r = rd.one(old, new, "a", seconds)
    assert r["same"] and r["stop_new"] and r["job_seconds"] == [4.0, 1.5]
    # read back from the data files (17 significant digits)
    assert r["max_displacement"] == pytest.approx(2e-6, rel=1e-9)
    assert r["max_strain_change"] == pytest.approx(1e-7)
    assert rd.one(old, new, "b")["max_displacement"] == 0.0
    [g] = rd.by_size([r, rd.one(old, new, "b", seconds)])
    assert (g["networks"], g["same"], g["job_seconds"]) == (2, 2, [6.0, 2.5])
    assert rd.main([str(old), str(new)]) == 0
    # another kept attempt is a changed answer: reported, and the exit status says so
    (new / "results/relaxed/b/relax.json").write_text(json.dumps(
        {**json.loads((new / "results/relaxed/b/relax.json").read_text()), "best_attempt": 7}))
    capsys.readouterr()
    assert rd.main([str(old), str(new)]) == 1
    assert "b: changed {'best_attempt': [1, 7]}" in capsys.readouterr().out
