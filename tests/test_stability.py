import numpy as np
import pytest

from springflow.analysis.modes import largest_frequency
from springflow.dynamics import build_ensemble
from springflow.mesh import regular
from springflow.relax import relax
from springflow.simulate import run_nve
from springflow.stability import (
    DtRefused,
    check_dt,
    check_residual,
    dt_for_budget,
    dt_limit,
    predicted_error,
)


def test_limit_and_refusals_name_the_numbers():
    om = 2.0
    assert dt_limit(om) == 1.0
    with pytest.raises(DtRefused, match=r"beyond the velocity-Verlet stability limit.*1 tau0"):
        check_dt(1.2, om, 1e-4)
    with pytest.raises(DtRefused, match=r"over the budget 0.0001; dt = .* meets it"):
        check_dt(0.5, om, 1e-4)
    check_dt(dt_for_budget(1e-4, om), om, 1e-4)
    assert predicted_error(dt_for_budget(1e-4, om, safety=1.0), om) == pytest.approx(1e-4)
    with pytest.raises(DtRefused, match="Tighten relaxation.dl_c"):
        check_residual(1e-6, 1e-10)


def test_omega_max_scales_with_stiffness():
    m = regular(2, 1)
    w1 = largest_frequency(m.positions, m.bonds, 1.0)
    assert largest_frequency(m.positions, m.bonds, 1e4) == pytest.approx(100 * w1, rel=1e-9)


@pytest.mark.lammps
@pytest.mark.parametrize("k0", [1.0, 1e4])
def test_dt_from_budget_meets_budget_on_a_real_run(tmp_path, k0):
    m = regular(3, 1)
    x = relax(m, workdir=tmp_path / "relax").positions
    om = largest_frequency(x, m.bonds, k0)
    budget = 1e-5
    dt = dt_for_budget(budget, om)
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1 * np.sqrt(k0)}, 1, 1)
    res = run_nve(ens, dt=dt, steps=int(10 / np.sqrt(k0) / dt), workdir=tmp_path / "nve",
                  energy_tolerance=budget, progress_every=1, k0=k0)
    assert res.max_rel_energy_error <= budget


def test_outcome_classes_follow_the_stability_limit():
    """Beyond 2/omega_max a run blew up whatever its error (and dt^2 advice would be
    wrong there); an error above 1 blew up; over the budget within the limit: dt^2."""
    from springflow.numerics import classify

    out, advice = classify(1.2, 1.0, 4.7e2, 1e-4)
    assert out == "blew up" and "beyond the stability limit" in advice and "dt^2" in advice
    assert classify(0.5, 1.0, 4.0e73, 1e-4)[0] == "blew up"
    out, advice = classify(0.5, 1.0, 4e-4, 1e-4)
    assert out == "over budget" and "dt x 0.5 meets 0.0001" in advice
    assert classify(0.1, 1.0, 1e-6, 1e-4) == ("ok", "")
