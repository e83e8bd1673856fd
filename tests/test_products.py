"""Each product's ``measure`` on small synthetic records with a known answer: no Snakemake,
no LAMMPS, no files (the runner ``make`` is tested once, writing to a temporary folder)."""

import json

import numpy as np
import pytest

from springflow import networks
from springflow.mesh import regular
from springflow.products import PRODUCTS, make, public
from springflow.records import Record, Run


def _run(network: dict, V: int, E: int, gamma: float, replicas: int, series=None,
         universes=None, **extra) -> Run:
    spec = networks.normalize(network)
    rec = {"network": {"name": networks.canonical_name(spec), **spec}, "V": V, "E": E,
           "disturbance": {"kind": "uniform", "gamma": gamma}, "replicas": replicas,
           "dt": 0.01, "duration": 100.0, "max_rel_energy_error": 1e-6, "seeds": [1],
           "stress_free": True, "residual_energy": 0.0, "residual_over_disturbance": 0.0,
           "minimum_energy": 0.0, "max_strain": 0.0, "remove_momentum": "none",
           "omega_max": 2.4,
           "scene": "energy_ratio", "left_basin": False,
           "min_ep_above_minimum": [0.0] * replicas,
           "rigid_body_kinetic_energy": [0.0] * replicas,
           "disturbance_energy": [1.0] * replicas,
           "provenance": {"lammps_version": "test", "config_hash": "0"}, "R": 1.0,
           "files": {}, **extra}
    return Run(rec, series=series, universes=universes)


R73 = {"kind": "regular", "p": 7, "q": 3}
AM = {"kind": "amorphous", "n": 1000, "seed": 1}


def test_registry_matches_modules():
    """Every Product a module of the package defines is in the registry under its name,
    and each has its required hooks (speeds_gaussian is the speeds product on another
    disturbance, not a module of its own)."""
    import importlib
    import pkgutil

    import springflow.products as package
    from springflow.products import Product

    modules = [importlib.import_module(f"{package.__name__}.{m.name}")
               for m in pkgutil.iter_modules(package.__path__) if not m.ispkg]
    found = {v.name: v for m in modules for v in vars(m).values() if isinstance(v, Product)}
    assert found and found == PRODUCTS
    assert PRODUCTS["speeds_gaussian"].plot is PRODUCTS["speeds"].plot
    for name, product in PRODUCTS.items():
        assert product.category and product.caption, name
        for fn in ("inputs", "options", "measure", "plot"):
            assert callable(getattr(product, fn)), (name, fn)


def test_shapes_of_the_icosahedron():
    mesh = regular(1, 0)
    rec = Record({"network": {"name": "regular_p1_q0", "kind": "regular", "p": 1, "q": 0},
                  "minimizer": "cg", "iterations": 0, "reached_dl_c": True, "dl_c": 1e-10,
                  "attempts": [{}], "provenance": {"lammps_version": "x", "config_hash": "0"}},
                 "results/relaxed/regular_p1_q0/relax.json")

    class Data:
        positions = mesh.positions

    out = PRODUCTS["shapes"].measure({"relax": [rec], "mesh": [mesh], "data": [Data]}, {})
    row = out["networks"][0]
    assert (row["V"], row["E"], row["F"]) == (12, 30, 20)
    assert row["coordination_histogram"] == {"5": 12}
    # each vertex of the icosahedron has the angle deficit 2 pi - 5 pi/3 = pi/3
    np.testing.assert_allclose(row["disclination_curvature"], np.pi / 3, rtol=1e-12)
    assert row["total_curvature_over_4pi"] == pytest.approx(1.0, abs=1e-12)
    assert row["max_strain"] < 1e-12 and row["stress_free"]
    assert row["out_of_plane_max"] == pytest.approx(0.0, abs=1e-12)
    assert row["minimized_data"] == "results/relaxed/regular_p1_q0/minimized.data"


def test_stress_free_study_fractions():
    def rec(V, seed, free):
        return Record({"network": {"name": f"amorphous_n{V}_s{seed}", "kind": "amorphous",
                                   "n": V, "seed": seed}, "V": V,
                       "max_strain": 1e-12 if free else 1e-2, "residual_energy": 0.0,
                       "stress_free": free, "best_attempt": 0, "attempts": [{"max_dl": 0.1}],
                       "strategy": {}})

    relax = [rec(50, 1, True), rec(50, 2, True), rec(50, 3, False), rec(100, 1, False)]
    topo = [{"topology": {"coordination_histogram": {"5": 12, "6": 38}}}] * 3 + \
        [{"topology": {"coordination_histogram": {"5": 14, "6": 84, "7": 2}}}]
    out = PRODUCTS["stress_free_study"].measure({"relax": relax, "topo": topo}, {})
    by_V = {b["V"]: b for b in out["by_V"]}
    assert by_V[50]["fraction"] == pytest.approx(2 / 3) and by_V[50]["networks"] == 3
    assert by_V[100]["fraction"] == 0.0
    assert by_V[50]["ci95_low"] < 2 / 3 < by_V[50]["ci95_high"]
    by_n7 = {tuple(b["n7_range"]): b for b in out["by_n7"]}
    assert by_n7[(0, 0)]["stress_free"] == 2 and by_n7[(1, 4)]["networks"] == 1


def _modes(V, zero=0, path="results/modes/regular_p7_q3/modes.json"):
    w2 = np.concatenate([np.zeros(6 + zero), np.linspace(0.01, 12, 3 * V - 6 - zero)])
    return Record({"predicted_ratio_soft": {"1e-06": V / (V - 2)}, "soft_modes": {"1e-06": zero},
                   "omega2": w2.tolist(), "zero_modes": zero,
                   "quartic": {"omega2": [], "c4": [], "gamma_crossover": []}}, path)


def test_energy_ratio_above_the_minimum_with_its_readings():
    t = np.arange(0, 100, 0.1)
    rng = np.random.default_rng(1)
    ep = 0.5 + 0.01 * rng.standard_normal((len(t), 4))
    ek = 1.25 * ep  # E_K/(E_P - E_min) = 1.25 exactly, sample by sample
    V, E, e_min = 792, 2370, 0.1
    k_rb = [0.02, 0.01, 0.03, 0.02]
    run = _run(R73, V, E, 0.1, 4, series={"energies": (t, ek, ep + e_min)},
               minimum_energy=e_min, rigid_body_kinetic_energy=k_rb, stress_free=False,
               max_strain=0.005)
    out = PRODUCTS["energy_ratio"].measure({"series": [run], "strain": [run], "window": [],
                                            "modes": [_modes(V)]},
                                           {"late_time": 50.0, "blocks": 5, "windows": [10.0],
                                            "series_scene": "energy_ratio"})
    case = out["cases"][0]
    assert case["late_ratio"] == pytest.approx(1.25, rel=1e-12)
    assert case["late_ratio_err"] == pytest.approx(0.0, abs=1e-12)
    late = t >= 50.0
    assert case["late_ratio_raw"] == pytest.approx(ek[late].mean() / (ep[late] + e_min).mean())
    assert case["paper_prediction"] == V / (V - 2)
    assert case["predicted_equipartition"] == pytest.approx((V + 2) / (V - 2))
    np.testing.assert_allclose(case["predicted_per_replica"],
                               [1 + 2 * k / (1 - k) for k in k_rb])
    w = 1 - np.array(k_rb)
    assert case["predicted_from_rigid_body"] == pytest.approx(
        np.sum(k_rb + w / 2) / np.sum(w / 2))
    # no zero modes: the zero-mode reading is the rigid-body one
    assert case["predicted_zero_modes_quartic"] == pytest.approx(case["predicted_from_rigid_body"])
    assert case["stress_free"] is False and case["left_basin"] is False
    law = out["strain_law"][0]
    assert law["mean_sq_strain"] == pytest.approx(2 * ep[late].mean() / E, rel=1e-12)
    assert law["mean_sq_strain_raw"] == pytest.approx(2 * (ep[late] + e_min).mean() / E)
    assert law["predicted"] == pytest.approx(V / (2 * E) * 0.01)
    assert "_series" not in public(out) and "modes" in public(out)
    rigid = next(e for e in out["explanation"] if e["hypothesis"] == "rigid_body_share")
    assert rigid["supported"] is False and rigid["fails_at_gamma"] == [0.1]


def test_energy_ratio_hypotheses_and_window_drift():
    """A harmonic network (ratio = its rigid-body prediction) supports the rigid-body share;
    a long run whose ratio settles late shows a window drift."""
    t = np.arange(0, 1000, 0.5)
    V, E = 200, 594
    rng = np.random.default_rng(2)
    ep = 0.5 + 0.001 * rng.standard_normal((len(t), 4))
    pred = 1 + 2 * 0.02 / 0.98
    harmonic = _run(AM, V, E, 1e-4, 4, series={"energies": (t, pred * ep, ep)},
                    rigid_body_kinetic_energy=[0.02] * 4)
    drift = 1.0 + 0.1 * np.exp(-t / 100.0)
    slow = _run(AM, V, E, 1e-4, 4, series={"energies": (t, (drift * ep.T).T, ep)},
                rigid_body_kinetic_energy=[0.02] * 4, scene="energy_ratio_long")
    modes = _modes(V, path="results/modes/amorphous_n1000_s1/modes.json")
    out = PRODUCTS["energy_ratio"].measure(
        {"series": [harmonic], "strain": [], "window": [slow], "modes": [modes]},
        {"late_time": 10.0, "blocks": 5, "windows": [50.0, 900.0],
         "series_scene": "energy_ratio"})
    hyp = {e["hypothesis"]: e for e in out["explanation"]}
    assert out["cases"][0]["late_ratio"] == pytest.approx(pred, rel=1e-9)
    assert hyp["incomplete_equilibration"]["supported"] is True
    d = hyp["incomplete_equilibration"]["measured"][0]
    assert d["ratio_shortest"] > d["ratio_longest"]
    assert [w["window"] for w in out["window_scan"]] == [50.0, 900.0]


def test_prestress_is_compared_at_one_V_only():
    from springflow.products.base import prestress_comparison

    def row(name, V, free, value, g=0.1):
        return {"network": {"kind": "amorphous", "n": V, "seed": 1}, "name": name, "V": V,
                "stress_free": free, "max_strain": 0.0 if free else 0.004, "gamma": g,
                "x": value}

    rows = [row("a", 200, True, 1.0), row("b", 200, False, 1.1), row("c", 1000, False, 2.0),
            {**row("r", 792, True, 5.0), "network": R73}]
    out = prestress_comparison(rows, "x")
    assert out["V"] == 200 and out["stress_free_network"] == "a"
    assert out["comparisons"][0]["relative"] == pytest.approx(0.1)
    assert prestress_comparison([rows[2], rows[3]], "x")["V"] is None


def test_spectra_of_a_known_tone():
    t = np.arange(0, 2000, 0.05)
    w, wg = 4.5, 0.86
    ek = 1.0 + 0.5 * np.cos(w * t) + 0.2 * np.cos(1.3 * t)
    rg = 1.0 + 0.01 * np.cos(wg * t)
    main = _run(R73, 792, 2370, 0.01, 1, series={"energies": (t, ek[:, None], ek[:, None])})
    breathe = _run(R73, 792, 2370, 0.01, 1, series={"rg": (t, rg[:, None])})
    breathe["disturbance"] = {"kind": "breathing", "amplitude": 0.01}
    out = PRODUCTS["spectra"].measure(
        {"main": [main], "table": [main], "breathing": [breathe], "modes": []},
        {"fraction": 0.01, "windows": [1000.0, 2000.0], "dominant": 3})
    tol = 2 * np.pi / 1000
    assert out["cases"][0]["omega_M"] == pytest.approx(w, abs=tol)
    assert out["table"][0]["period_M"] == pytest.approx(2 * np.pi / w, rel=0.01)
    assert out["breathing"][0]["omega_g"] == pytest.approx(wg, abs=tol)
    assert "_t" not in out["breathing"][0]


def test_crumpling_collapse_times_and_gamma_c():
    t = np.arange(0, 100.0, 1.0)

    def y(times):
        # R_g^2/R^2 = 1 until each replica's collapse time, then 0.1; inf: never
        return np.stack([np.where(t < tc, 1.0, 0.1) for tc in times], axis=1)

    runs = []
    for g, times in ((0.1, [np.inf, np.inf, np.inf, 50.0]), (0.2, [10.0, 20.0, 30.0, np.inf])):
        for spec in (R73, AM):
            r = _run(spec, 792, 2370, g, 4, series={"rg": (t, np.sqrt(y(times)))})
            r["duration"] = 99.0
            runs.append(r)
    out = PRODUCTS["crumpling"].measure(
        {"runs": runs}, {"threshold": 0.5, "series_network": "regular_p7_q3",
                         "snapshot_gamma": None})
    c = next(c for c in out["collapse"] if c["gamma"] == 0.2 and c["family"] == "regular")
    assert c["tau_c"][:3] == [10.0, 20.0, 30.0] and c["censored"] == [False] * 3 + [True]
    assert c["collapsed"] == 3 and c["median_tau_c"] == 20.0
    # a quarter collapse at 0.1, three quarters at 0.2: half at 0.15 by interpolation
    assert out["gamma_c"]["regular"]["gamma_c"] == pytest.approx(0.15)
    assert set(out["gamma_c"]) == {"regular", "amorphous"}
    assert out["snapshot_times"] == []


def test_crumpling_dt_check_pairs_runs_by_network_and_gamma():
    """The dt check's runs are compared with the crumpling runs of their network and Gamma,
    kept out of tau_c and Gamma_c, and a run twice as slow to collapse is not equivalent."""
    t = np.arange(0, 100.0, 1.0)

    def y(times):
        return np.stack([np.where(t < tc, 1.0, 0.1) for tc in times], axis=1)

    seeds = [[5, k] for k in range(4)]
    ref, test = [], []
    for g, times in ((0.2, [10.0, 20.0, 30.0, 40.0]), (0.3, [5.0, 6.0, 7.0, 8.0])):
        ref.append(_run(R73, 792, 2370, g, 4, series={"rg": (t, np.sqrt(y(times)))},
                        seeds=seeds, dt=0.02, duration=99.0))
        slow = [2 * x for x in times] if g == 0.3 else times
        test.append(_run(R73, 792, 2370, g, 4, series={"rg": (t, np.sqrt(y(slow)))},
                         seeds=seeds, dt=0.04, duration=99.0))
    out = PRODUCTS["crumpling"].measure(
        {"runs": ref, "dt_runs": test},
        {"threshold": 0.5, "series_network": "regular_p7_q3", "snapshot_gamma": None,
         "dt_check": {"scene": "crumpling_dt", "margin": 0.1}})
    assert len(out["collapse"]) == 2  # the check's runs are not collapse rows
    rows = out["dt_equivalence"]["per_gamma"]
    assert [(r["gamma"], r["dt_reference"], r["dt_test"]) for r in rows] == \
        [(0.2, 0.02, 0.04), (0.3, 0.02, 0.04)]
    assert rows[0]["ratio"] == pytest.approx(1.0) and rows[0]["equivalent"]
    assert rows[1]["ratio"] == pytest.approx(2.0) and not rows[1]["equivalent"]
    assert all(r["paired"] for r in rows)
    assert not out["dt_equivalence"]["pooled"]["equivalent"]
    assert len(out["runs"]) == 4


def _speed_universe(vp_of_frame, n=4000, seed=0):
    import MDAnalysis as mda
    from MDAnalysis.coordinates.memory import MemoryReader

    rng = np.random.default_rng(seed)
    vel = np.stack([rng.standard_normal((n, 3)) * vp / np.sqrt(2) for vp in vp_of_frame])
    u = mda.Universe.empty(n, trajectory=True, velocities=True)
    u.load_new(np.zeros_like(vel, dtype=np.float32), format=MemoryReader,
               velocities=vel.astype(np.float32), dt=0.5)
    return u


def test_speeds_recover_the_most_probable_speed():
    vp = 0.3
    u = _speed_universe([vp] * 12)
    run = _run(R73, 1000, 2994, 0.1, 4, universes={"velocities": u})
    out = PRODUCTS["speeds"].measure({"runs": [run]}, {})
    case = out["cases"][0]
    assert case["v_p"] == pytest.approx(vp, rel=0.03)
    assert case["v_p_equipartition"] == pytest.approx(vp, rel=0.03)
    # equilibrium from the start: delta_f stays at its noise level
    assert case["delta_f_initial"] < 0.05


def test_speeds_gaussian_is_its_own_product():
    u = _speed_universe([0.2] * 8)
    run = _run(R73, 1000, 2994, 0.1, 4, universes={"velocities": u})
    run["disturbance"] = {"kind": "gaussian", "mu": 0.1, "sigma": 0.01}
    out = PRODUCTS["speeds_gaussian"].measure({"runs": [run]}, {})
    assert out["product"] == "speeds_gaussian"
    assert {"mu", "sigma"} <= set(out["cases"][0]) and "gamma" not in out["cases"][0]


def test_work_precision_slope_of_a_known_error_law():
    rows = [{"name": "r", "gamma": 0.1, "dt": dt, "outcome": "ok",
             "max_rel_energy_error": 0.5 * dt**2} for dt in (0.005, 0.01, 0.02, 0.04)]
    rows.append({"name": "r", "gamma": 0.1, "dt": 0.5, "outcome": "refused or blew up",
                 "max_rel_energy_error": None})
    out = PRODUCTS["work_precision"].measure({"rows": [Record({"rows": rows})]}, {})
    assert out["slope"] == pytest.approx(2.0, abs=1e-9)
    assert out["fit"]["prefactor"] == pytest.approx(0.5, rel=1e-9)
    assert out["fit"]["points"] == 4


def test_stability_keeps_every_row():
    rows = [{"case": "a", "outcome": "ok"}, {"case": "b", "outcome": "refused"}]
    out = PRODUCTS["stability"].measure({"rows": [Record({"rows": rows})]}, {})
    assert out["rows"] == rows


def test_make_writes_figure_and_json_without_private_keys(tmp_path, monkeypatch):
    rows = [{"name": "r", "gamma": 0.1, "dt": dt, "outcome": "ok", "network": R73,
             "max_rel_energy_error": 0.5 * dt**2, "loop_seconds": 1.0, "V": 12,
             "atom_steps_per_second": 1e7} for dt in (0.01, 0.02)]
    (tmp_path / "rows.json").write_text(json.dumps({"rows": rows}))
    monkeypatch.chdir(tmp_path)
    from springflow.integrity import checked, write_manifest
    from springflow.stages.job import Job, run

    with pytest.raises(ValueError, match="rows.json: no manifest lists it"):
        make(PRODUCTS["work_precision"], {"rows": ["rows.json"]}, {}, "wp.png", "wp.pdf",
             "wp.json")  # a stage output is never read unvouched
    write_manifest("rows.json", [], {"stage": "work_precision"})
    out = run(Job("product", {"product": "work_precision"}, {"rows": ["rows.json"]},
                  {"png": "wp.png", "pdf": "wp.pdf", "json": "wp.json",
                   "caption": "wp.caption.md"}, {}))
    assert (tmp_path / "wp.png").stat().st_size > 0 and (tmp_path / "wp.pdf").stat().st_size
    assert json.loads((tmp_path / "wp.json").read_text()) == out
    assert out["runs"] == ["rows.json"]
    for f in ("wp.json", "wp.png", "wp.pdf"):  # the product's own manifest vouches for it
        checked(f)
