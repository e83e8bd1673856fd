import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def lmp() -> list[str]:
    """The LAMMPS command. LAMMPS is a dependency: a missing lmp fails, never skips."""
    from springflow.lammps.runner import find_lmp

    return find_lmp()


@pytest.fixture
def clean_env(monkeypatch):
    monkeypatch.delenv("SPRINGFLOW_LMP", raising=False)
    return os.environ


def pytest_report_header(config):
    return f"python: {sys.executable}"


SNAKEMAKE = Path(sys.executable).parent / "snakemake"
"""The Snakemake of the environment the tests run in."""


def snakemake_cmd(work: Path, root: Path = ROOT, *args: str, profile: Path | None = None,
                  cores: int | None = 2, snakefile: Path | None = None) -> list[str]:
    """The command line of a Snakemake run of the project at ``root`` in ``work``: with
    ``profile`` its options instead of ``--cores``."""
    cmd = [str(SNAKEMAKE), "--snakefile", str(snakefile or root / "Snakefile"),
           "--directory", str(work)]
    if profile is not None:
        cmd += ["--profile", str(profile)]
    elif cores is not None:
        cmd += ["--cores", str(cores)]
    return cmd + list(args)


def snakemake(work: Path, root: Path = ROOT, *args: str, env: dict | None = None,
              wait: bool = True, timeout: float = 1800, stdout=subprocess.DEVNULL,
              cwd: Path | None = None, **options):
    """Run Snakemake on the project at ``root`` in ``work`` (the one helper of the tests):
    the finished process with its output captured, or (``wait=False``) the running one,
    its output to ``stdout``. ``options``: those of :func:`snakemake_cmd`."""
    cmd = snakemake_cmd(work, root, *args, **options)
    if not wait:
        return subprocess.Popen(cmd, env=env, stdout=stdout, stderr=subprocess.STDOUT,
                                text=True, cwd=cwd or work)
    return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout,
                          cwd=cwd or work)
