"""Finding and running the LAMMPS executable, and turning its failures into exceptions."""

from __future__ import annotations

import functools
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .process import (  # noqa: F401 - the process helpers the runner uses
    INPUTS_DIR,
    _kill_group,
    die_with_parent,
    portable_command,
    sweep_shared_memory,
)


class LammpsError(RuntimeError):
    """A LAMMPS run failed: an ERROR line, a non-zero exit, a signal, or bad output."""

    def __init__(self, message: str, log: Path | None = None):
        super().__init__(message if log is None else f"{message} (log: {log})")
        self.log = log


class LammpsTimeout(LammpsError):
    """A LAMMPS run killed at its timeout: the machine or the job is at fault, not the
    physics, so experiments that record a failed run as an outcome re-raise it."""


class LammpsNotFound(RuntimeError):
    """No LAMMPS executable could be found."""


@functools.lru_cache(maxsize=1)
def wheel_binary() -> tuple[str, str] | None:
    """The ``lammps`` wheel's compiled ``lmp`` and the MPICH library directory it needs.

    The wheel's ``lmp`` on ``PATH`` is a Python launcher: it starts an interpreter, looks
    up MPICH's ``libmpi.so`` and LAMMPS plugins in the package metadata, sets
    ``LD_LIBRARY_PATH`` and then runs the compiled binary, about 0.1-0.2 CPU-s per run
    (``benchmarks/RESULTS.md``). springflow does the same look-up once per process and
    starts the binary itself. None when the wheel is not installed this way, or when
    LAMMPS plugins are registered (then the launcher, which sets their path, is used).
    """
    from importlib import metadata  # once per process, only by a job that runs LAMMPS

    spec = importlib.util.find_spec("lammps")
    if spec is None or not spec.submodule_search_locations:
        return None
    binary = Path(next(iter(spec.submodule_search_locations))) / "lmp"
    if not (binary.is_file() and os.access(binary, os.X_OK)):
        return None
    try:
        if metadata.entry_points(group="lammps.plugins"):
            return None
        libs = [f for f in metadata.files("mpich") or () if "libmpi.so" in str(f)]
    except metadata.PackageNotFoundError:
        return None
    if not libs:
        return None
    return str(binary), str(Path(libs[0].locate()).parent.resolve())


PMI_PREFIXES = ("PMI_", "PMIX_", "PMI2_")
"""Variables a process manager sets for the ranks it starts (srun's PMI plugins, hydra)."""


def lammps_env(cmd: list[str], single_rank: bool = False) -> dict[str, str] | None:
    """Environment for running ``cmd``: with MPICH's library directory on
    ``LD_LIBRARY_PATH`` when ``cmd`` starts the wheel's binary (directly or under an MPI
    launcher); for a single rank started without a launcher, without the PMI variables of
    an enclosing job step (inside ``srun`` with a PMI plugin, MPICH would try to join that
    step and fail in ``PMI_Init``). None: inherit the environment as it is."""
    wheel = wheel_binary()
    pmi = single_rank and any(k.startswith(PMI_PREFIXES) for k in os.environ)
    if (wheel is None or wheel[0] not in cmd) and not pmi:
        return None
    env = dict(os.environ)
    if pmi:
        env = {k: v for k, v in env.items() if not k.startswith(PMI_PREFIXES)}
    if wheel is not None and wheel[0] in cmd:
        env["LD_LIBRARY_PATH"] = os.pathsep.join(
            p for p in (env.get("LD_LIBRARY_PATH", ""), wheel[1]) if p)
    return env


def find_lmp(executable: str | os.PathLike | None = None) -> list[str]:
    """Command prefix that starts LAMMPS.

    Looked up in this order: ``executable`` (from config ``lammps.executable``, e.g. a
    cluster build), the environment variable ``SPRINGFLOW_LMP``, the compiled ``lmp`` of
    the ``lammps`` wheel (:func:`wheel_binary`, started without its Python launcher), the
    ``lmp`` launcher beside this Python interpreter, then ``lmp`` on ``PATH``.

    Raises
    ------
    LammpsNotFound
        With a message naming what was tried and how to fix it.
    """
    for cand in (executable, os.environ.get("SPRINGFLOW_LMP")):
        if cand:
            path = shutil.which(str(cand))
            if path:
                return [path]
            raise LammpsNotFound(f"LAMMPS executable {str(cand)!r} was not found or is not "
                                 "executable (config lammps.executable / $SPRINGFLOW_LMP)")
    wheel = wheel_binary()
    if wheel is not None:
        return [wheel[0]]
    beside = Path(sys.executable).parent / "lmp"
    if beside.is_file() and os.access(beside, os.X_OK):
        return [str(beside)]
    path = shutil.which("lmp")
    if path:
        return [path]
    raise LammpsNotFound(
        "no LAMMPS executable found: looked for the lammps wheel's binary, 'lmp' beside "
        f"{sys.executable} and on PATH. Install the LAMMPS wheel with "
        "`python -m pip install -e .` (it depends on lammps[mpi]), or set "
        "lammps.executable in config.yaml to a LAMMPS binary.")


def executable_version(cmd: list[str]) -> str:
    """The version line a LAMMPS executable prints for ``-h`` (read once per version of the
    file); LammpsNotFound when it does not answer as LAMMPS does."""
    p = Path(cmd[0])
    st = p.stat()
    return _version(str(p), st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=8)
def _version(path: str, mtime_ns: int, size: int) -> str:
    cmd = [path]
    try:
        proc = subprocess.run([*cmd, "-h"], capture_output=True, text=True, timeout=60,
                              env=lammps_env(cmd, single_rank=True), stdin=subprocess.DEVNULL)
        out = proc.stdout
    except (OSError, subprocess.SubprocessError) as exc:
        raise LammpsNotFound(f"{path} could not be started ({exc})") from None
    for line in out.splitlines():
        if line.startswith("Large-scale Atomic/Molecular Massively Parallel Simulator"):
            return line.split(" - ", 1)[-1].strip()
    raise LammpsNotFound(f"{path} is not LAMMPS: `{Path(path).name} -h` does not print "
                         "LAMMPS's banner")


def mpi_launcher(nprocs: int) -> list[str]:
    """How to start ``nprocs`` MPI ranks: ``$SPRINGFLOW_MPI_LAUNCHER`` if set (e.g.
    ``srun``), ``srun -n`` inside a SLURM allocation, else the ``mpiexec`` of the MPICH
    wheel beside this Python (then on ``PATH``)."""
    custom = os.environ.get("SPRINGFLOW_MPI_LAUNCHER")
    if custom:
        return [*custom.split(), "-n", str(nprocs)]
    if "SLURM_JOB_ID" in os.environ and shutil.which("srun"):
        return ["srun", "-n", str(nprocs)]
    mpiexec = shutil.which("mpiexec", path=str(Path(sys.executable).parent)) or "mpiexec"
    return [mpiexec, "-np", str(nprocs)]


@dataclass
class LammpsRun:
    """A finished LAMMPS run."""

    command: list[str]
    log: Path
    log_text: str
    wall_seconds: float
    warnings: list[str] = field(default_factory=list)

    @property
    def version(self) -> str:
        return lammps_version(self.log_text)


def lammps_version(log_text: str) -> str:
    """LAMMPS version string from the first line of a log, e.g. '22 Jul 2025 - Update 4'."""
    m = re.search(r"^LAMMPS \((.+?)\)", log_text, re.M)
    return m.group(1) if m else "unknown"


def _error_line(*texts: str) -> str | None:
    for text in texts:
        for line in text.splitlines():
            if line.startswith("ERROR") or " ERROR:" in line[:40]:
                return line.strip()
    return None


def run_lammps(
    script: str | os.PathLike,
    variables: dict[str, object],
    log: str | os.PathLike,
    *,
    cwd: str | os.PathLike | None = None,
    executable: str | os.PathLike | None = None,
    nprocs: int = 1,
    timeout: float | None = None,
    on_progress: Callable[[str], None] | None = None,
    progress_s: float = 10.0,
) -> LammpsRun:
    """Run a LAMMPS input script as a subprocess and keep its log.

    Parameters
    ----------
    script : input script; a bare name is looked up in ``lammps_inputs/``.
    variables : passed as ``-var NAME VALUE`` (overriding the script's ``index`` defaults);
        ``inputs`` (the input directory, for ``include``) is added when absent.
    log : where LAMMPS writes its log.
    cwd : working directory of the run.
    executable : LAMMPS binary (see :func:`find_lmp`).
    nprocs : MPI ranks; > 1 runs under ``mpiexec -np``.
    timeout : seconds before the run is killed and reported as failed.
    on_progress : called with the log's text every ``progress_s`` seconds while LAMMPS runs.

    Raises
    ------
    LammpsError
        Quoting the LAMMPS ``ERROR`` line, or naming the exit code or signal.
    """
    script, log, cmd = _command(script, variables, log, executable, nprocs, cwd)
    sweep_shared_memory()  # what killed runs before this one left behind
    t0 = time.perf_counter()
    # its own process group (a timeout ends the launcher and its ranks together), and a
    # parent-death signal: if this process dies (its job killed), LAMMPS dies with it
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, stdin=subprocess.DEVNULL, start_new_session=True,
                            preexec_fn=die_with_parent,
                            env=lammps_env(cmd, single_rank=nprocs == 1))
    try:
        stdout, stderr = _wait(proc, script, log, timeout, on_progress, progress_s)
    except BaseException:
        _kill_group(proc)
        raise
    finally:
        sweep_shared_memory(proc.pid)
    proc = subprocess.CompletedProcess(cmd, proc.returncode, stdout, stderr)
    wall = time.perf_counter() - t0
    text = log.read_text(errors="replace") if log.is_file() else ""
    _check_finished(proc, text, script, log)
    warnings = [ln.strip() for ln in text.splitlines() if ln.startswith("WARNING")]
    return LammpsRun(cmd, log, text, wall, warnings)


def relative_to_run(value: object, cwd: str | os.PathLike | None = None) -> object:
    """A ``-var`` value as LAMMPS gets it: an absolute path (a path object, or a string
    starting with ``/``) relative to the run's working directory ``cwd`` (default: this
    process's), its trailing ``/`` kept; anything else unchanged. LAMMPS echoes the
    commands that use a value into its log, which is kept with the results and must name
    no absolute machine path."""
    text = os.fspath(value) if isinstance(value, os.PathLike) else value
    if not (isinstance(text, str) and os.path.isabs(text)):
        return value
    # both sides with symbolic links resolved: the kernel walks ``..`` physically
    rel = os.path.relpath(os.path.realpath(text), os.path.realpath(cwd or os.getcwd()))
    return f"{rel}/" if text.endswith("/") else rel


def _command(script, variables, log, executable, nprocs, cwd=None
             ) -> tuple[Path, Path, list[str]]:
    """The input script and log paths resolved, and the command line that runs them (its
    ``-var`` paths relative to ``cwd``, see :func:`relative_to_run`)."""
    script = Path(script)
    if not script.is_absolute() and not script.exists():
        script = INPUTS_DIR / script
    if not script.is_file():
        raise FileNotFoundError(f"LAMMPS input script not found: {script}")
    if not isinstance(nprocs, int) or nprocs < 1:
        raise ValueError(f"nprocs must be a positive integer, got {nprocs!r}")
    log = Path(log).resolve()
    log.parent.mkdir(parents=True, exist_ok=True)
    variables = {"inputs": INPUTS_DIR, **variables}
    for k, v in variables.items():
        if any(c.isspace() for c in str(v)):
            raise ValueError(f"LAMMPS variable {k} = {str(v)!r} contains white space: LAMMPS "
                             "splits its input lines at spaces, so file paths must have none "
                             "(move the project or results to a path without spaces)")
    variables = {k: relative_to_run(v, cwd) for k, v in variables.items()}
    cmd = find_lmp(executable)
    if nprocs > 1:
        cmd = [*mpi_launcher(nprocs), *cmd]
    cmd += ["-in", str(script), "-log", str(log), "-screen", "none", "-nocite"]
    for k, v in variables.items():
        cmd += ["-var", str(k), str(v)]
    return script, log, cmd


def _wait(proc: subprocess.Popen, script: Path, log: Path, timeout: float | None,
          on_progress: Callable[[str], None] | None, progress_s: float) -> tuple[str, str]:
    """Wait for ``proc``, calling ``on_progress`` with the log every ``progress_s`` s; kill
    its process group and raise :class:`LammpsTimeout` after ``timeout`` s."""
    deadline = None if timeout is None else time.monotonic() + timeout
    while True:
        wait = None if on_progress is None else progress_s
        if deadline is not None:
            left = max(0.0, deadline - time.monotonic())
            wait = left if wait is None else min(wait, left)
        try:
            return proc.communicate(timeout=wait)
        except subprocess.TimeoutExpired as exc:
            if deadline is not None and time.monotonic() >= deadline:
                _kill_group(proc)
                raise LammpsTimeout(
                    f"LAMMPS run of {script.name} killed after its {timeout:.0f} s "
                    "timeout (raise lammps.timeout_factor or lammps.timeout_floor_s if "
                    "the machine is busy)", log) from exc
            if on_progress is not None and log.is_file():
                on_progress(log.read_text(errors="replace"))


def _check_finished(proc: subprocess.CompletedProcess, text: str, script: Path,
                    log: Path) -> None:
    """Raise :class:`LammpsError` unless the run exited cleanly and finished its log:
    quoting its ``ERROR`` line, naming its exit code or signal, or saying it wrote no
    LAMMPS log (``text`` is the log's content)."""
    err = _error_line(text, proc.stdout, proc.stderr)
    if err:
        raise LammpsError(f"LAMMPS {script.name} failed: {err}", log)
    if proc.returncode != 0:
        code = proc.returncode
        if code < 0:
            how = f"was killed by signal {-code}"
        elif code > 128:  # the lmp wrapper exits with 256 - signal when lmp is killed
            how = f"exited with code {code} (killed by signal {256 - code})"
        else:
            how = f"exited with code {code}"
        tail = (proc.stderr or proc.stdout or "no output").strip().splitlines()[-3:]
        raise LammpsError(f"LAMMPS {script.name} {how}: {' | '.join(tail)}", log)
    if "Total wall time" not in text:
        if not text.startswith("LAMMPS ("):
            raise LammpsError(f"{proc.args[0]} ran {script.name} but wrote no LAMMPS log "
                              f"(exit status {proc.returncode}): it may not be LAMMPS; point "
                              "lammps.executable or $SPRINGFLOW_LMP at a LAMMPS binary, or "
                              "unset them to use the lammps wheel's", log)
        raise LammpsError(f"LAMMPS {script.name} ended without finishing its log", log)


def ghost_cutoff(positions: np.ndarray, bonds: np.ndarray) -> str:
    """``comm_modify cutoff`` for a network: longer than any bond can become (a longer one
    stops LAMMPS with "Bond atoms missing", a clear failure), short enough for MPI ranks to
    pay off: max(5, 4 x the longest bond), l0."""
    x, b = np.asarray(positions), np.asarray(bonds)
    longest = float(np.max(np.linalg.norm(x[b[:, 1]] - x[b[:, 0]], axis=1)))
    return f"{max(5.0, 4.0 * longest):.3f}"
