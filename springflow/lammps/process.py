"""The lifetime of a LAMMPS process: its parent-death signal, killing its process group,
removing the MPICH shared memory it leaves when killed, and its command line as records
keep it (no absolute machine path)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

INPUTS_DIR = Path(__file__).resolve().parents[2] / "lammps_inputs"
"""The LAMMPS input scripts (``in.*``, ``obs.*``) of the package; the runner starts them."""


SHM_DIR = Path("/dev/shm")
"""Where MPICH keeps the shared-memory segment of each process (``mpich_shm_<pid hex>_*``):
removed by MPICH at a clean exit, left behind by a killed one."""


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def sweep_shared_memory(pid: int | None = None) -> list[str]:
    """Remove MPICH shared-memory segments a LAMMPS process left behind: that of ``pid``
    (a run this process started and that has ended), and every one of this user's whose
    process is no longer alive (runs killed with their job, whose parent could not clean
    up). Segments of live processes are never touched. Returns the removed paths."""
    removed = []
    if not SHM_DIR.is_dir():
        return removed
    uid = os.getuid()
    for f in SHM_DIR.glob("mpich_shm_*"):
        parts = f.name.split("_")
        try:
            owner = int(parts[2], 16)
            mine = f.stat().st_uid == uid
        except (IndexError, ValueError, OSError):
            continue
        if mine and (owner == pid or (owner != pid and not _alive(owner))):
            try:
                f.unlink()
                removed.append(str(f))
            except OSError:
                pass
    return removed


def portable_command(cmd: list[str]) -> str:
    """A LAMMPS command line as a record keeps it: no absolute machine path (the
    executable by name, the input scripts as ``lammps_inputs/``, the working directory's
    files relative to it)."""
    from ..io import without_workdir

    parts = [Path(cmd[0]).name, *cmd[1:]] if cmd else []
    text = " ".join(parts).replace(str(INPUTS_DIR), "lammps_inputs")
    return without_workdir(text)


def die_with_parent() -> None:
    """In a child before exec: ask the kernel to SIGKILL it when its parent thread ends
    (Linux ``prctl(PR_SET_PDEATHSIG)``; elsewhere nothing)."""
    if sys.platform.startswith("linux"):
        import ctypes
        import signal

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG = 1


def _kill_group(proc: subprocess.Popen) -> None:
    import signal

    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()
