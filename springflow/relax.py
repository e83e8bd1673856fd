"""Relaxation of a spring network to its lowest-energy shape with LAMMPS minimizers.

Strategy (:func:`relax`), every stage a real LAMMPS run of ``lammps_inputs/in.minimize``:

1. **direct**: the built network (on its sphere) is minimized with the configured
   minimizer (default ``cg``) until max|l - l0| < dl_c;
2. **polish**: if that minimizer stalls above dl_c (LAMMPS cg can stop at ~5e-10 with
   "linesearch alpha is zero"), FIRE continues from where it stopped;
3. **multi-start**: if the network is still strained (a local minimum with
   seven- or eight-fold vertices typically stalls at max|l - l0| ~ 1e-2), up to
   ``starts`` further attempts run while the best max|l - l0| is above
   ``restart_above`` (default: the stress-free threshold 1e-9). Each begins from the
   built positions compressed radially by a factor from ``compressions`` plus a seeded
   random jitter, is annealed by cooled Langevin dynamics (``anneal_steps``), then
   minimized and polished. The attempt with the smallest max|l - l0| is kept.

Every attempt is recorded, so that a product can say what was reached and how.
"""

from __future__ import annotations

import os
import tempfile
import warnings
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from .analysis.shape import residual_force_max, spring_energy
from .defaults import DEFAULTS
from .lammps.runner import LammpsError, LammpsTimeout
from .mesh.base import Mesh
from .minimize import MINIMIZERS, MinimizeResult, minimize  # noqa: F401 - its one step

_D = DEFAULTS["relaxation"]
_L = DEFAULTS["lammps"]
@dataclass(frozen=True)
class RelaxStrategy:
    """Budget and choices of :func:`relax` (see the module docstring).

    Attributes
    ----------
    dl_c : float, target max|l - l0|, l0
    minimizer : str, main minimizer (``sd`` is the paper's; ``cg`` is fastest here)
    polish : str or None, minimizer that continues a stalled run
    maxiter : int, iterations per minimization
    starts : int, extra attempts after the direct one (0: none)
    compressions : tuple of float, radial scale factors of the extra attempts
    jitter : float, standard deviation of the random displacement of each start, l0
    anneal_steps : int, cooled Langevin steps before minimizing an extra attempt
    anneal_T : float, initial annealing temperature, k0 l0^2
    seed : int, seeds the jitter and the annealing
    restart_above : float, extra attempts run only while the best max|l - l0| exceeds
        this (l0); a slowly converging but stress-free network is not restarted
    multistart_max_V : int or None, no extra attempts for networks with more particles
        (the stress-free study found none rescued above V = 200)
    force_free_below : float or None, k0 l0: each minimization (attempts, polish, probe)
        also stops once the largest net force max|F_i|/k0 is below this, so a network that
        cannot reach ``dl_c`` stops force-free instead of at ``maxiter`` (None: off). A
        soft network can stop while its shape still moves (small largest force, large
        displacement along a soft mode): benchmarks/RESULTS.md section u measures where
        it keeps the answer
    """

    dl_c: float = _D["dl_c"]
    minimizer: str = _D["minimizer"]
    polish: str | None = _D["polish"]
    maxiter: int = _D["maxiter"]
    starts: int = _D["starts"]
    compressions: tuple[float, ...] = tuple(_D["compressions"])
    jitter: float = _D["jitter"]
    anneal_steps: int = _D["anneal_steps"]
    anneal_T: float = _D["anneal_T"]
    seed: int = _D["seed"]
    restart_above: float = _D["restart_above"]
    multistart_max_V: int | None = _D["multistart_max_V"]
    force_free_below: float | None = None

    def __post_init__(self):
        if not (np.isfinite(self.dl_c) and self.dl_c > 0):
            raise ValueError(f"dl_c must be > 0, got {self.dl_c!r}")
        for name in ("minimizer", "polish"):
            val = getattr(self, name)
            if val is not None and val not in MINIMIZERS:
                raise ValueError(f"{name} must be one of {MINIMIZERS}, got {val!r}")
        if self.starts < 0 or self.anneal_steps < 0 or self.jitter < 0 or self.maxiter < 1:
            raise ValueError("starts, anneal_steps and jitter must be >= 0, maxiter >= 1")
        if not self.compressions or any(not (0 < c <= 1.5) for c in self.compressions):
            raise ValueError(f"compressions must be factors in (0, 1.5], got {self.compressions}")
        f = self.force_free_below
        if f is not None and not (np.isfinite(f) and f > 0):
            raise ValueError(f"force_free_below must be > 0 or None, got {f!r}")


FORCE_FREE_RELEASE = 1e-9
"""A relaxation is force-free (finished) when a further minimization releases at most
this fraction of its stored spring energy."""


FORCE_FREE_FLOOR = 1e-20
"""... or releases at most this much (k0 l0^2): round-off, far below any disturbance energy
the workflow runs (Gamma = 1e-6 brings V x 5e-13)."""


class RelaxationWarning(UserWarning):
    """:func:`relax` ended without max|l - l0| < dl_c (a strained or unfinished minimum)."""


class RelaxationError(RuntimeError):
    """:func:`relax` ended without max|l - l0| < dl_c and was asked to raise."""


@dataclass
class RelaxResult:
    """Outcome of :func:`relax`: the best attempt and the record of all of them.

    Attributes
    ----------
    reached : max|l - l0| < dl_c (stress-free to dl_c)
    residual_force_max : largest |F| of the kept positions (k0 l0), measured in numpy
    releasable_energy : spring energy a further minimization to dl_c/10 released from
        the kept positions (k0 l0^2); what a run could still gain from an unfinished
        relaxation. None if the probe was not run.
    probe : the record of the probe minimization
    force_free : a minimum: dl_c reached, or (strained) the probe released at most
        :data:`FORCE_FREE_RELEASE` of the stored energy (without a probe: residual force
        below k0 dl_c). LAMMPS's line searches stop at residual forces ~1e-9 k0 l0 on
        strained minima, where a further minimization releases ~1e-16 k0 l0^2.
    """

    positions: np.ndarray
    max_dl: float
    energy: float
    iterations: int
    minimizer: str
    reached: bool
    best_attempt: int
    attempts: list[dict] = field(default_factory=list)
    lammps_version: str = ""
    residual_force_max: float = float("nan")
    releasable_energy: float | None = None
    force_free: bool = False
    probe: dict | None = None

    def summary(self) -> dict:
        d = asdict(self)
        d.pop("positions")
        return d


def _attempt(start: np.ndarray, bonds: np.ndarray, s: RelaxStrategy, workdir: Path, tag: str,
             anneal_steps: int, seed: int, run_opts: dict) -> tuple[MinimizeResult, dict]:
    res = minimize(start, bonds, dl_c=s.dl_c, style=s.minimizer, maxiter=s.maxiter,
                   workdir=workdir, tag=tag, anneal_steps=anneal_steps,
                   anneal_T=s.anneal_T, seed=seed, **run_opts)
    iters, styles, wall = res.iterations, [res.style], res.wall_seconds
    if res.max_dl >= s.dl_c and s.polish and res.max_dl < 1e-6:
        # stalled close to a stress-free state: polish; a strained minimum is left alone
        pol = minimize(res.positions, bonds, dl_c=s.dl_c, style=s.polish, maxiter=s.maxiter,
                       workdir=workdir, tag=f"{tag}.polish", **run_opts)
        iters += pol.iterations
        wall += pol.wall_seconds
        styles.append(pol.style)
        if pol.max_dl <= res.max_dl:
            res = pol
    return res, {"tag": tag, "minimizer": "+".join(styles), "max_dl": res.max_dl,
                 "energy": res.energy, "iterations": iters, "stop": res.stop,
                 "anneal_steps": anneal_steps, "wall_seconds": wall}


def _unreached_message(out: RelaxResult, dl_c: float, V: int) -> str:
    """What :func:`relax` says of a relaxation that missed ``dl_c``: a force-free strained
    minimum (a valid start) or an unfinished relaxation."""
    fmax, releasable = out.residual_force_max, out.releasable_energy
    what = (f"a force-free strained minimum (a further minimization released "
            f"{releasable if releasable is not None else 0.0:.2e} k0 l0^2, largest residual "
            f"force {fmax:.2e} k0 l0): a valid start whose stored energy {out.energy:.3e} "
            "k0 l0^2 is reported"
            if out.force_free else
            f"an unfinished relaxation (largest residual force {fmax:.2e} k0 l0, "
            f"releasable energy {releasable if releasable is not None else float('nan'):.2e}"
            " k0 l0^2): raise maxiter or starts")
    return (f"relax: max|l - l0| = {out.max_dl:.3e} l0 did not reach dl_c = {dl_c:.1e} "
            f"(V = {V}, {len(out.attempts)} LAMMPS runs); this is {what}")


def _best_attempt(mesh: Mesh, s: RelaxStrategy, workdir: Path, run_opts: dict):
    """The built start, then (up to V = ``multistart_max_V``) compressed and jittered
    restarts until one reaches max(dl_c, restart_above).

    Returns
    -------
    ((the best attempt's MinimizeResult, its record, its index), every attempt's record,
    LAMMPS version)
    """
    rng = np.random.default_rng(s.seed)
    best, record, version = None, [], ""
    x0 = mesh.positions - mesh.positions.mean(axis=0)
    starts = s.starts if s.multistart_max_V is None or mesh.V <= s.multistart_max_V else 0
    for k in range(1 + starts):
        if k == 0:
            start, steps = x0, 0
        else:
            c = s.compressions[(k - 1) % len(s.compressions)]
            start = c * x0 + s.jitter * rng.standard_normal(x0.shape)
            steps = s.anneal_steps
        try:
            res, info = _attempt(start, mesh.bonds, s, workdir, f"attempt{k}", steps,
                                 int(rng.integers(1, 900_000_000)), run_opts)
        except LammpsError as exc:
            if k == 0 or isinstance(exc, LammpsTimeout):
                raise
            record.append({"tag": f"attempt{k}", "error": str(exc)})
            continue
        info["start"] = "built" if k == 0 else f"compressed x{c:g}, jitter {s.jitter:g}"
        record.append(info)
        version = res.lammps_version
        if best is None or res.max_dl < best[0].max_dl:
            best = (res, info, k)
        if best[0].max_dl < max(s.dl_c, s.restart_above):
            break
    return best, record, version


def _probe(res, bonds: np.ndarray, s: RelaxStrategy, workdir: Path, k: int,
           run_opts: dict) -> tuple[float, dict]:
    """A further minimization to dl_c/10 from the kept attempt ``k``'s positions: the
    spring energy it released (m l0^2/tau0^2) and its record; the kept positions stay."""
    pr = minimize(res.positions, bonds, dl_c=s.dl_c / 10, style=s.polish or s.minimizer,
                  maxiter=s.maxiter, workdir=workdir, tag="probe", **run_opts)
    releasable = spring_energy(res.positions, bonds) - spring_energy(pr.positions, bonds)
    return releasable, {"tag": "probe", "minimizer": pr.style, "max_dl": pr.max_dl,
                        "energy": pr.energy, "iterations": pr.iterations, "stop": pr.stop,
                        "start": f"attempt{k} (kept), to dl_c/10",
                        "released_energy": releasable, "wall_seconds": pr.wall_seconds}


def relax(
    mesh: Mesh,
    strategy: RelaxStrategy | None = None,
    workdir: str | os.PathLike | None = None,
    executable: str | None = None,
    timeout_factor: float = _L["timeout_factor"],
    timeout_floor_s: float = _L["timeout_floor_s"],
    probe: bool = True,
    on_unreached: str = "warn",
) -> RelaxResult:
    """Relax ``mesh`` towards its lowest-energy (stress-free if possible) shape.

    Parameters
    ----------
    mesh : network with k0 = l0 = 1 springs.
    strategy : RelaxStrategy, default RelaxStrategy().
    workdir : where LAMMPS inputs and logs go (default: a temporary directory, removed).
    executable : LAMMPS binary (see :func:`springflow.lammps.runner.find_lmp`).

    Returns
    -------
    RelaxResult. ``reached`` tells whether max|l - l0| < dl_c. When it is not,
    ``on_unreached`` decides: ``"warn"`` (a :class:`RelaxationWarning` that tells a
    force-free strained minimum, a valid start, from an unfinished relaxation),
    ``"raise"`` (:class:`RelaxationError`) or ``"ignore"``.
    probe : run a further minimization to dl_c/10 from the kept positions and record the
        energy it released (``releasable_energy``); the kept positions are unchanged.
    """
    if on_unreached not in ("warn", "raise", "ignore"):
        raise ValueError(f"on_unreached must be warn, raise or ignore, got {on_unreached!r}")
    if strategy is not None and not isinstance(strategy, RelaxStrategy):
        raise ValueError(f"strategy must be a RelaxStrategy, got {strategy!r}")
    s = strategy or RelaxStrategy()
    if workdir is None:
        with tempfile.TemporaryDirectory(prefix="springflow-relax-") as tmp:
            return relax(mesh, s, tmp, executable, timeout_factor, timeout_floor_s, probe,
                         on_unreached)
    workdir = Path(workdir)
    # every minimization of this relaxation: attempts, their polish and the probe
    run_opts = {"executable": executable, "timeout_factor": timeout_factor,
                "timeout_floor_s": timeout_floor_s, "force_free_below": s.force_free_below}
    (res, info, k), record, version = _best_attempt(mesh, s, workdir, run_opts)
    fmax = residual_force_max(res.positions, mesh.bonds)
    releasable, probe_info = (_probe(res, mesh.bonds, s, workdir, k, run_opts) if probe
                              else (None, None))
    out = RelaxResult(
        positions=res.positions, max_dl=res.max_dl, energy=res.energy,
        iterations=sum(a.get("iterations", 0) for a in record),
        minimizer=info["minimizer"], reached=res.max_dl < s.dl_c, best_attempt=k,
        attempts=record, lammps_version=version, residual_force_max=fmax,
        releasable_energy=releasable, probe=probe_info,
        force_free=res.max_dl < s.dl_c or (
            fmax < s.dl_c if releasable is None
            else releasable <= max(FORCE_FREE_RELEASE * res.energy, FORCE_FREE_FLOOR)))
    if not out.reached and on_unreached != "ignore":
        msg = _unreached_message(out, s.dl_c, mesh.V)
        if on_unreached == "raise":
            raise RelaxationError(msg)
        warnings.warn(msg, RelaxationWarning, stacklevel=2)
    return out
