"""The relaxation of the speed distribution to Maxwell--Boltzmann, frame by frame, in
MDAnalysis's ``AnalysisBase`` pattern (``_prepare``, ``_single_frame``, ``_conclude``).

Works on any Universe with velocities: a LAMMPS dump through
:func:`springflow.trajectory.open_universe`, or arrays in memory (``MemoryReader``).
"""

from __future__ import annotations

import numpy as np
from MDAnalysis.analysis.base import AnalysisBase

from . import speeds as spd


def _speeds(atoms) -> np.ndarray:
    ts = atoms.universe.trajectory.ts
    if not ts.has_velocities:
        raise ValueError(f"frame {ts.frame} of the trajectory has no velocities")
    return np.linalg.norm(atoms.velocities.astype(float), axis=1)


class SpeedQuantile(AnalysisBase):
    """The largest per-frame ``q``-quantile of the speeds (fixes the histogram range).

    Results: ``results.top`` (l0/tau0).
    """

    def __init__(self, atoms, q: float = 0.999, **kwargs):
        super().__init__(atoms.universe.trajectory, **kwargs)
        self._atoms, self._q = atoms, q

    def _prepare(self):
        self.results.top = 0.0

    def _single_frame(self):
        self.results.top = max(self.results.top, float(np.quantile(_speeds(self._atoms),
                                                                   self._q)))


class SpeedHistograms(AnalysisBase):
    """Speed densities of every frame on fixed bins, and the pooled late frames.

    Results: ``density`` (frames, bins); ``late_density`` (bins,) of the last
    ``late_frames`` frames pooled; ``late_v2`` <v^2> over those frames.
    """

    def __init__(self, atoms, edges: np.ndarray, late_frames: int = 5, **kwargs):
        super().__init__(atoms.universe.trajectory, **kwargs)
        self._atoms, self._edges, self._late = atoms, np.asarray(edges), late_frames

    def _prepare(self):
        self._dens, self._counts, self._v2 = [], [], []
        self._late_counts = np.zeros(len(self._edges) - 1)
        self._late_n, self._late_v2 = 0, 0.0
        self._first_late = self.n_frames - self._late

    def _single_frame(self):
        sp = _speeds(self._atoms)
        self._dens.append(spd.speed_density(sp, self._edges))
        self._counts.append(np.histogram(sp, bins=self._edges)[0])
        self._v2.append(float(np.mean(sp * sp)))
        if self._frame_index >= self._first_late:
            self._late_counts += np.histogram(sp, bins=self._edges)[0]
            self._late_n += len(sp)
            self._late_v2 += float(np.sum(sp * sp))

    def _conclude(self):
        self.results.density = self._dens
        self.results.counts = self._counts
        self.results.mean_v2 = self._v2
        self.results.late_density = self._late_counts / (self._late_n * np.diff(self._edges))
        self.results.late_v2 = self._late_v2 / self._late_n


GOF_ALPHA = 0.05
"""Level of the per-frame chi-square test against Maxwell--Boltzmann."""


def speed_relaxation(universe, bins: int = 60, late_frames: int = 5) -> dict:
    """delta_f(t) of a run from its velocity trajectory: histograms of all replicas' speeds
    per frame, f0 the Maxwell--Boltzmann fit to the pooled last ``late_frames`` frames.

    Two passes over the frames (memory of one frame): the first fixes the bins to
    [0, 1.1 x the largest 99.9% quantile], the second histograms every frame; then
    :func:`relaxation_from_histograms`.
    """
    atoms = universe.atoms
    rng = SpeedQuantile(atoms).run()
    times = np.asarray(rng.times, float)
    edges = np.linspace(0.0, 1.1 * rng.results.top, bins + 1)
    h = SpeedHistograms(atoms, edges, late_frames).run()
    n = len(atoms)
    counts = np.array(h.results.counts, float)
    over = n - counts.sum(axis=1)
    return relaxation_from_histograms(times, np.column_stack([counts, over]), edges,
                                      np.array(h.results.mean_v2), late_frames)


THINNING = (0.5, 0.25)
"""The fractions of the sampled speeds the completion time is measured again on
(binomial thinning of every histogram: as if fewer replicas had run)."""


def thinned_completion(times: np.ndarray, counts: np.ndarray, edges: np.ndarray,
                       fractions=THINNING, seed: int = 0, late_frames: int = 5) -> dict:
    """The completion time on histograms keeping each counted speed with probability f:
    {f: time} for f in ``fractions``. Independent particles thinned binomially are exactly
    a smaller sample; the completion time is stable across replica counts when these agree
    with the full one."""
    rng = np.random.default_rng(seed)
    c = np.asarray(counts, float)
    cen = 0.5 * (edges[1:] + edges[:-1])
    w = np.diff(edges)
    out = {}
    for f in fractions:
        k = rng.binomial(c.astype(np.int64), f).astype(float)
        n = k.sum(axis=1)
        dens = k[:, :-1] / (n[:, None] * w[None, :])
        late = slice(len(times) - late_frames, None)
        A, vp = spd.fit_maxwell_boltzmann(cen, k[late, :-1].sum(axis=0) / (n[late].sum() * w))
        f0 = spd.maxwell_boltzmann(cen, A, vp)
        df = np.array([spd.delta_f(d, f0, w) for d in dens])
        out[f"{f:g}"] = spd.completion_time(times, df)
    return out


def relaxation_from_histograms(times: np.ndarray, counts: np.ndarray, edges: np.ndarray,
                               mean_v2: np.ndarray, late_frames: int = 5) -> dict:
    """delta_f(t), the Maxwell--Boltzmann fit and the goodness-of-fit readings from speed
    histograms alone (from a velocity trajectory, or made inside LAMMPS by the ``speeds``
    observable).

    Parameters
    ----------
    times : (F,) tau0; counts : (F, B + 1) counts in the B bins of ``edges`` and, last,
        above the range; edges : (B + 1,) l0/tau0; mean_v2 : (F,) <v^2> of each frame

    Returns
    -------
    dict with times (tau0), delta_f, v_p and A of the fit, bin centres, f0, the first and
    the late density, relaxation_time (tau0), v_p_equipartition = sqrt(2 <v^2> / 3) of the
    late frames, the chi-square p-values, gof_time, noise_floor_time, completion_time and
    the completion time on thinned histograms (:func:`thinned_completion`).
    """
    times = np.asarray(times, float)
    counts = np.asarray(counts, float)
    edges = np.asarray(edges, float)
    c = 0.5 * (edges[1:] + edges[:-1])
    w = np.diff(edges)
    n = counts.sum(axis=1)
    dens = counts[:, :-1] / (n[:, None] * w[None, :])
    late = slice(len(times) - late_frames, None)
    f_last = counts[late, :-1].sum(axis=0) / (n[late].sum() * w)
    A, vp = spd.fit_maxwell_boltzmann(c, f_last)
    f0 = spd.maxwell_boltzmann(c, A, vp)
    df = np.array([spd.delta_f(d, f0, w) for d in dens])
    tests = [spd.chi2_maxwell_boltzmann(cnt[:-1], edges, v2, over=cnt[-1])
             for cnt, v2 in zip(counts, mean_v2, strict=True)]
    pvals = np.array([p for _, p, _ in tests])
    late_v2 = float(np.sum(np.asarray(mean_v2)[late] * n[late]) / n[late].sum())
    return {"times": times, "delta_f": df, "v_p": vp, "A": A, "centres": c,
            "f0": f0, "f_first": dens[0], "f_last": f_last,
            "relaxation_time": spd.relaxation_time(times, df),
            "completion_time": spd.completion_time(times, df),
            "completion_time_thinned": thinned_completion(times, counts, edges,
                                                          late_frames=late_frames),
            "chi2_p_values": pvals, "chi2_dof": [d for _, _, d in tests],
            "gof_time": spd.gof_time(times, pvals, GOF_ALPHA),
            "noise_floor_time": spd.noise_floor_time(times, df),
            "v_p_equipartition": float(np.sqrt(2 * late_v2 / 3))}
