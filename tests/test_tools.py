"""The command-line tools answer a user error in one line (no traceback, exit status 2),
a closed pipe quietly, and an empty or missing tree as an error (reliability issue #37
cases 6 and 11; the `springflow` command)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from springflow.integrity import write_manifest

ROOT = Path(__file__).resolve().parents[1]
SPRINGFLOW = str(Path(sys.executable).parent / "springflow")


def _tool(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, timeout=300)


def _one_line(proc, message):
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert any(message in ln for ln in lines), proc.stderr
    return lines


def _runs(work: Path, n: int) -> None:
    """``n`` NVE run records with their manifests (the fields the run table reads)."""
    for i in range(n):
        rec = work / "results" / "s" / "net" / f"gamma{i}" / "run.json"
        rec.parent.mkdir(parents=True)
        rec.write_text(json.dumps({"V": 12, "replicas": 1, "dt": 0.01, "steps": 10,
                                   "max_rel_energy_error": 1e-5, "energy_tolerance": 1e-3}))
        write_manifest(rec, [], {"stage": "nve", "scene": "s", "network": "net",
                                 "case": f"gamma{i}"})


def test_runtable_on_a_missing_or_empty_tree_is_an_error(tmp_path):
    _one_line(_tool("springflow.runtable", tmp_path / "nope"), "no results/ folder here")
    (tmp_path / "empty" / "results").mkdir(parents=True)
    _one_line(_tool("springflow.runtable", tmp_path / "empty"), "no NVE runs")


def test_runtable_into_a_closed_pipe_ends_quietly(tmp_path):
    """`springflow.runtable | head` ended in a BrokenPipeError traceback at 4416eec."""
    _runs(tmp_path, 400)
    proc = subprocess.Popen([sys.executable, "-m", "springflow.runtable", str(tmp_path)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # the reader (head) is gone before the table is written
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 0, err
    assert "Traceback" not in err and "BrokenPipe" not in err, err
    ok = _tool("springflow.runtable", tmp_path)
    assert ok.returncode == 0 and len(ok.stdout.splitlines()) == 401


@pytest.mark.parametrize("args, message", [
    (("springflow.stress_free_scale", "targets", "nope.yaml"), "nope.yaml: no such file"),
    (("springflow.stress_free_scale", "record", "nope", "--out", "x.json"),
     "nope: no such run folder"),
    (("springflow.reference", "ship", "nope", "--time", "t.txt", "--prediction", "p.json"),
     "nope: no such working folder"),
    (("springflow.seedcheck", "nope_a", "nope_b"), "nope_a: not a workflow directory"),
    (("springflow.export", "results/x/y/z/run.json", "frames", "out.xyz"),
     "run.json: no such file"),
    (("springflow.compare", "a", "b", "--config", "nope.yaml"), "nope.yaml: no such file"),
    (("springflow.compare", "a", "b"), "a: no such folder"),
    (("springflow.verify", "nope"), "nope: no such results folder"),
])
def test_every_tool_answers_a_missing_path_in_one_line(tmp_path, args, message):
    lines = _one_line(_tool(*args, cwd=tmp_path), message)
    assert "delete it and rerun" not in " ".join(lines)


def test_the_springflow_command_lists_and_dispatches_its_subcommands(tmp_path):
    top = subprocess.run([SPRINGFLOW, "--help"], capture_output=True, text=True)
    assert top.returncode == 0
    for cmd in ("run", "verify", "compare", "runs", "export", "page", "ship", "seedcheck",
                "predict"):
        assert f"  {cmd} " in top.stdout
        sub = subprocess.run([SPRINGFLOW, cmd, "--help"], capture_output=True, text=True)
        assert sub.returncode == 0 and "usage" in sub.stdout, (cmd, sub.stderr)
    bad = subprocess.run([SPRINGFLOW, "frobnicate"], capture_output=True, text=True)
    assert bad.returncode == 2 and "unknown command 'frobnicate'" in bad.stderr


def test_springflow_predict_prices_a_config_and_refuses_a_missing_one(root):
    """`springflow predict` is benchmarks/predict_cost.py: the .test config's NVE jobs
    priced, a missing file one line with exit 2."""
    ok = subprocess.run([SPRINGFLOW, "predict", str(root / ".test/config.yaml")],
                        capture_output=True, text=True, cwd=root)
    assert ok.returncode == 0 and "predicted:" in ok.stdout, ok.stderr
    bad = subprocess.run([SPRINGFLOW, "predict", "nothere.yaml"], capture_output=True,
                         text=True, cwd=root)
    assert bad.returncode == 2 and "nothere.yaml: no such file" in bad.stderr
    assert "Traceback" not in bad.stderr


@pytest.mark.parametrize("extra, message", [
    (["--configfile", "nope.yaml"], "--configfile nope.yaml: no such config file"),
    (["--configfile=nope.yaml"], "--configfile nope.yaml: no such config file"),
    (["--directory", "nowhere"], "--directory nowhere: no such folder"),
    (["--configfile", "dup.yaml"], "duplicate key 'scenes'"),
])
def test_springflow_run_checks_the_config_files_before_snakemake(tmp_path, extra, message):
    """A missing --configfile was 27 lines of Snakemake's traceback at 4416eec."""
    (tmp_path / "config.yaml").write_text((ROOT / ".test" / "config.yaml").read_text())
    (tmp_path / "dup.yaml").write_text("scenes: {}\nscenes: {}\n")
    proc = subprocess.run([SPRINGFLOW, "run", "-n", *extra], capture_output=True, text=True,
                          cwd=tmp_path, timeout=300)
    _one_line(proc, message)


def test_springflow_run_starts_snakemake_with_its_options(tmp_path):
    (tmp_path / "config.yaml").write_text((ROOT / ".test" / "config.yaml").read_text())
    proc = subprocess.run([SPRINGFLOW, "run", "-n", "--cores", "1", "--quiet", "rules"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "nve_ratio" in proc.stdout + proc.stderr


def test_a_case_the_config_does_not_have_is_no_rule_not_a_keyerror(tmp_path):
    """results/<scene>/<network>/<case>/run.json for a case no scene has was an
    InputFunctionException (KeyError) at 4416eec."""
    (tmp_path / "config.yaml").write_text((ROOT / ".test" / "config.yaml").read_text())
    proc = subprocess.run([SPRINGFLOW, "run", "-n", "--cores", "1",
                           "results/spec/regular_p2_q0/gamma1e-320/run.json"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    assert "No rule to produce results/spec/regular_p2_q0/gamma1e-320/run.json" in out, out
    assert "KeyError" not in out and "InputFunctionException" not in out


def _disturbed_runs(work: Path) -> None:
    for i, (g, err) in enumerate(((0.01, 3e-5), (0.1, 9e-5), (0.1, 1e-5))):
        rec = work / "results" / "s" / f"net{i}" / f"gamma{g}" / "run.json"
        rec.parent.mkdir(parents=True)
        rec.write_text(json.dumps({"V": 12, "replicas": 2, "dt": 0.01, "steps": 10,
                                   "disturbance": {"kind": "uniform", "gamma": g},
                                   "max_rel_energy_error": err, "energy_tolerance": 1e-3}))
        write_manifest(rec, [], {"stage": "nve", "scene": "s", "network": f"net{i}",
                                 "case": f"gamma{g}"})


def test_springflow_runs_filters_sorts_and_formats(tmp_path):
    """`springflow runs`: the disturbance value as a number, --where and --sort, a table,
    CSV or JSON; a bad clause named in one line."""
    _disturbed_runs(tmp_path)

    def runs(*args):
        return subprocess.run([SPRINGFLOW, "runs", str(tmp_path), *args], capture_output=True,
                              text=True, timeout=120)

    js = runs("--where", "gamma == 0.1", "--sort=-max_rel_energy_error", "--format", "json")
    assert js.returncode == 0, js.stderr
    rows = json.loads(js.stdout)
    assert [r["network"] for r in rows] == ["net1", "net2"]
    assert all(r["gamma"] == 0.1 and r["disturbance"] == "uniform" for r in rows)
    table = runs("--where", "gamma < 0.05", "--format", "table")
    lines = table.stdout.splitlines()
    assert lines[0].split()[:4] == ["scene", "network", "case", "gamma"] and len(lines) == 2
    piped = runs()  # not a terminal: CSV
    assert piped.stdout.splitlines()[0].startswith("scene,network,case,disturbance,gamma")
    bad = runs("--where", "gamma = 1")
    _one_line(bad, "--where 'gamma = 1': each clause is 'column op value'")
    unknown = runs("--sort", "colour")
    _one_line(unknown, "--sort 'colour': not a column")
