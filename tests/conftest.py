import os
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
