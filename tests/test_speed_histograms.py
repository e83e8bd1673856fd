"""Speed histograms made inside LAMMPS (the ``speeds`` observable) against the same
histograms counted from a velocity dump of the same run: equal count for count on the
same frames and bins; the speed-relaxation analysis gives the same answer from either."""

import numpy as np
import pytest

from springflow.analysis.speed_relaxation import relaxation_from_histograms
from springflow.dynamics import build_ensemble
from springflow.mesh import regular
from springflow.relax import relax
from springflow.simulate import SPEED_BINS, run_nve, speed_bin_width
from springflow.trajectory import frames, open_universe

pytestmark = pytest.mark.lammps


@pytest.mark.parametrize("log_per_decade", [10, 0])
def test_lammps_histograms_equal_the_dump_count_for_count(tmp_path, log_per_decade):
    m = regular(4, 0)
    x = relax(m, workdir=tmp_path / "relax").positions
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1}, 4, 1)
    every = 1 if log_per_decade else 50
    res = run_nve(ens, dt=0.01, steps=2000, workdir=tmp_path / "nve",
                  observables={"velocities": every, "speeds": every},
                  velocity_log_per_decade=log_per_decade)
    h = np.loadtxt(res.files["speeds"], ndmin=2)
    edges = np.arange(SPEED_BINS + 1) * speed_bin_width(ens)
    dumped = {}
    for t, _, v in frames(open_universe(res.data, res.files["velocities"], 0.01), "velocities"):
        sp = np.linalg.norm(v, axis=1)
        dumped[round(t / 0.01)] = (np.histogram(sp, np.append(edges, np.inf))[0],
                                   float(np.sum(sp * sp)))
    assert len(h) >= 20 and set(h[:, 0].astype(int)) <= set(dumped)
    for row in h:
        counts, v2 = dumped[int(row[0])]
        np.testing.assert_array_equal(row[2:].astype(int), counts)
        assert row[1] == pytest.approx(v2, rel=1e-6)
    # the analysis from LAMMPS's histograms and from the dump's, on the same frames
    steps = h[:, 0].astype(int)
    n = h[:, 2:].sum(axis=1)
    a = relaxation_from_histograms(steps * 0.01, h[:, 2:], edges, h[:, 1] / n)
    d = np.array([dumped[s][0] for s in steps])
    b = relaxation_from_histograms(steps * 0.01, d, edges,
                                   np.array([dumped[s][1] for s in steps]) / n)
    np.testing.assert_allclose(a["delta_f"], b["delta_f"], rtol=1e-6)
    assert a["v_p"] == pytest.approx(b["v_p"], rel=1e-6)
