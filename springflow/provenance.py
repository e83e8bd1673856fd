"""One provenance block for every record, product and report: which springflow (version,
commit, uncommitted changes), which config (hash, files, a copy kept by hash), which
LAMMPS, when."""

from __future__ import annotations

import datetime
import functools
import os
import subprocess
from pathlib import Path

from . import __version__
from .integrity import params_hash as config_hash
from .layout import CONFIGS

CONFIG_FILES_ENV = "SPRINGFLOW_CONFIG_FILES"
"""The workflow's config files, set by the Snakefile for its jobs (os.pathsep-separated)."""


@functools.lru_cache(maxsize=1)
def source_state() -> tuple[str | None, bool | None]:
    """(commit, dirty) of the git checkout springflow runs from; (None, None) outside one."""
    root = Path(__file__).resolve().parents[1]
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"],
                                capture_output=True, text=True, timeout=10)
        if commit.returncode != 0:
            return None, None
        status = subprocess.run(["git", "-C", str(root), "status", "--porcelain",
                                 "--untracked-files=no"], capture_output=True, text=True,
                                timeout=10)
        return commit.stdout.strip(), bool(status.stdout.strip())
    except (OSError, subprocess.TimeoutExpired):
        return None, None


def provenance(config: dict | None, lammps_version: str | list | None = None) -> dict:
    """The provenance block: ``springflow_version``, ``commit``, ``dirty``, ``config_hash``,
    ``config_file``, ``lammps_version``, ``date`` (UTC, ISO 8601)."""
    commit, dirty = source_state()
    from .records import rel

    files = [rel(f) for f in os.environ.get(CONFIG_FILES_ENV, "").split(os.pathsep) if f]
    return {"springflow_version": __version__, "commit": commit, "dirty": dirty,
            "config_hash": None if config is None else config_hash(config),
            "config_file": files or None, "lammps_version": lammps_version,
            "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds")}


def linear_algebra() -> list[dict]:
    """The BLAS libraries loaded in this process and the kernels each dispatched to
    (threadpoolctl's ``internal_api``, ``version``, ``architecture`` and the library's file
    name). OpenBLAS picks its kernels when it is loaded, from the CPU (``OPENBLAS_CORETYPE``
    overrides the choice); the amorphous build's relaxation on the sphere (L-BFGS-B and
    FIRE) amplifies their round-off into another network, so a mesh record keeps them."""
    from threadpoolctl import threadpool_info

    return [{"api": i.get("internal_api"), "version": i.get("version"),
             "architecture": i.get("architecture"), "library": Path(i["filepath"]).name}
            for i in threadpool_info() if i.get("user_api") == "blas"]


def keep_config(config: dict) -> Path:
    """Keep the merged config a job ran with as ``results/configs/<hash>.yaml`` (once)."""
    from .io import atomic_path

    path = Path(CONFIGS.format(config_hash=config_hash(config)))
    if not path.is_file():
        with atomic_path(path) as tmp:
            import yaml

            tmp.write_text(yaml.safe_dump(config, sort_keys=True))
    return path


def lammps_versions(records) -> str | list | None:
    """The LAMMPS version(s) behind a product's records (one string if one)."""
    found = set()
    for group in records.values():
        for r in group:
            prov = r.get("provenance") if isinstance(r, dict) else None
            if isinstance(prov, dict) and prov.get("lammps_version"):
                found.add(prov["lammps_version"])
            for row in (r.get("rows") or []) if isinstance(r, dict) else []:
                if isinstance(row, dict) and row.get("lammps_version"):
                    found.add(row["lammps_version"])
    return None if not found else (found.pop() if len(found) == 1 else sorted(found))
