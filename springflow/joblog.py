"""A workflow job's log and lifetime: stdout, stderr and logging go to its Snakemake log;
the job ends when Snakemake does.

Kept free of heavy imports so that a script can call it first, before anything that
could fail, and every message of the job ends up in its log.
"""

import logging
import os
import signal
import sys


def _end_with_parent() -> None:
    """SIGTERM this process when the thread that started it (a Snakemake job thread) ends,
    Snakemake killed included; SIGTERM raises SystemExit, so cleanup runs and LAMMPS,
    started with its own parent-death signal, ends too."""
    if not sys.platform.startswith("linux"):
        return
    import ctypes

    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    if os.getppid() == 1:  # the parent died before the signal was armed
        raise SystemExit("the Snakemake process that started this job has ended")


def _terminate(signum, frame):
    raise SystemExit(f"job ended by signal {signum} (Snakemake ended or the job was killed)")


_WORKDIR: list[str] = []
"""The LAMMPS working folder of the job this process runs (:func:`remove_on_failure`)."""


def remove_on_failure(workdir: str | None) -> None:
    """A job that fails leaves nothing behind: Snakemake removes its declared outputs, and
    this its LAMMPS working folder ``workdir``, after the last lines of its LAMMPS logs are
    copied into the job's log (:func:`log_to`), so that a full disk is not left fuller."""
    _WORKDIR[:] = [workdir] if workdir else []


def log_to(path: str, workdir: str | None = None) -> None:
    """Redirect this process's stdout, stderr and the logging module to ``path``; end the
    job with Snakemake. A failure is also copied to the original stderr, so that it is
    seen when the log cannot be written (a full disk). ``workdir``: the job's LAMMPS working
    folder, removed if the job fails (:func:`remove_on_failure`)."""
    remove_on_failure(workdir)
    original = sys.stderr
    fh = open(path, "w", buffering=1)  # noqa: SIM115 - lives as long as the job
    sys.stdout = sys.stderr = fh
    logging.basicConfig(stream=fh, level=logging.INFO)
    signal.signal(signal.SIGTERM, _terminate)
    _end_with_parent()

    def hook(kind, value, tb):
        import traceback

        if _user_error(value):  # one line naming the file or key, no traceback
            text = f"error: {value}\n"
        else:
            text = "".join(traceback.format_exception(kind, value, tb))
        for stream in (fh, original):
            try:
                stream.write(text)
                stream.flush()
            except OSError:
                pass
        for folder in _WORKDIR:
            _remove_workdir(folder, fh)

    sys.excepthook = hook


def _remove_workdir(workdir: str, fh) -> None:
    """Copy the last lines of a failed job's LAMMPS logs into its log, then remove its
    working folder (never through a link out of the working directory)."""
    from pathlib import Path

    from .io import remove_tree

    try:
        for log in sorted(Path(workdir).rglob("*.log"))[:5]:
            tail = log.read_text(errors="replace").splitlines()[-15:]
            fh.write(f"--- the last lines of {log} (removed with its folder) ---\n")
            fh.write("\n".join(tail) + "\n")
        fh.flush()
    except OSError:
        pass
    try:
        remove_tree(workdir)
    except Exception:  # noqa: BLE001 - the job has failed already; its error is logged
        pass


def _user_error(exc: BaseException) -> bool:
    """Whether ``exc`` is an error of the inputs, not of springflow: a file its manifest does
    not vouch for, a path a link leads out of the working directory, a refused timestep or
    start (each message names the file or key and what to do)."""
    from .io import CorruptFile, OutsideWorkdir

    names = {"DtRefused", "StartRefused", "EnergyConservationError", "LammpsTimeout",
             "LammpsNotFound"}
    # OSError: a read-only results folder, an input deleted while the job ran (the
    # message names the file)
    return isinstance(exc, (CorruptFile, OutsideWorkdir, OSError)) or \
        type(exc).__name__ in names
