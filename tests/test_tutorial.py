"""examples/tutorial.py runs as written: the public API from build to plot."""

import subprocess
import sys

import pytest

import springflow

pytestmark = pytest.mark.lammps


def test_public_api_names_resolve():
    for name in springflow.__all__:
        assert getattr(springflow, name) is not None, name


def test_tutorial_runs(tmp_path, root):
    proc = subprocess.run([sys.executable, str(root / "examples" / "tutorial.py"),
                           str(tmp_path)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "(7,0): V = 492" in proc.stdout
    assert "max relative energy error" in proc.stdout
    assert (tmp_path / "kinetic_energy.png").stat().st_size > 10_000
