"""Small file helpers: atomic writes so that no half-written output is taken as complete."""

from __future__ import annotations

import contextlib
import json
import math
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path


def current_umask() -> int:
    """The process's umask (read by setting it and setting it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def without_workdir(text: str) -> str:
    """``text`` (a message that may name files by absolute path, as LAMMPS errors do) with
    the working directory's path removed: results hold no absolute machine path."""
    root = str(Path.cwd().resolve())
    return str(text).replace(root + os.sep, "").replace(root, ".")


class OutsideWorkdir(OSError):
    """A relative path of the workflow that a symbolic link leads out of the working
    directory: springflow neither deletes nor writes there."""


def check_inside(path: str | os.PathLike) -> Path:
    """``path``, refused (:class:`OutsideWorkdir`, naming it and where it leads) when it is
    relative, as every path of the workflow is, and a symbolic link on the way leads out of
    the working directory. Absolute paths (an API user's own choice) are not checked."""
    path = Path(path)
    if path.is_absolute():
        return path
    root = Path.cwd().resolve()
    real = (root / path).resolve()
    if real != root and root not in real.parents:
        raise OutsideWorkdir(f"{path}: a symbolic link leads it to {real}, outside the "
                             f"working directory {root}; springflow does not delete or "
                             "write there (remove the link)")
    return path


def remove_tree(path: str | os.PathLike) -> None:
    """Delete a job's working directory (if any) after :func:`check_inside`; a symbolic link
    itself is removed, never followed."""
    import shutil

    path = check_inside(path)
    if path.is_symlink():
        path.unlink()
    elif path.exists():
        shutil.rmtree(path, ignore_errors=True)


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; move it into place only on success (a
    relative ``path`` must stay inside the working directory: :func:`check_inside`)."""
    path = check_inside(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        os.close(fd)
        # mkstemp makes the file 0600; results are for collaborators: the umask decides
        os.chmod(tmp, 0o666 & ~current_umask())
    except OSError as exc:
        raise OSError(exc.errno, f"could not write {path}: {exc.strerror}") from exc
    tmp = Path(tmp)
    try:
        yield tmp
        os.replace(tmp, path)
    except OSError as exc:
        raise OSError(exc.errno, f"could not write {path}: {exc.strerror}") from exc
    finally:
        tmp.unlink(missing_ok=True)


def write_text(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def write_json(path: str | os.PathLike, data) -> None:
    """Write ``data`` as indented, strict JSON atomically: NaN and inf (a value the data do
    not determine, such as a median beyond the window) become null."""
    text = json.dumps(_finite(json.loads(json.dumps(data, default=_default))), indent=2,
                      allow_nan=False)
    with atomic_path(path) as tmp:
        tmp.write_text(text + "\n")


def _finite(o):
    if isinstance(o, float):
        return o if math.isfinite(o) else None
    if isinstance(o, dict):
        return {k: _finite(v) for k, v in o.items()}
    if isinstance(o, list):
        return [_finite(v) for v in o]
    return o


def _default(o):
    import numpy as np

    if isinstance(o, np.bool_):
        return bool(o)
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serializable: {type(o).__name__}")


def sha256(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes (hex)."""
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


class CorruptFile(ValueError):
    """A file whose bytes differ from the checksum its writer recorded."""
