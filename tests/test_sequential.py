"""The sequential crumpling design: its decision rule, its batches as prefixes of the fixed
design (real LAMMPS runs), the merged files, its readings against the fixed design's
on the fixed 60-replica record, and the shipped reference's replica counts as the design's."""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from springflow.analysis.crumpling import collapse_times
from springflow.analysis.sequential import (
    batch_sizes,
    decide,
    exact_interval,
    replicas_needed,
)
from springflow.batches import check_sequential, run_batches
from springflow.dynamics import build_ensemble
from springflow.lammps.outputs import read_ave_time_vector
from springflow.mesh import regular
from springflow.relax import relax
from springflow.simulate import NVERun, run_nve

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "reference" / "paper-fidelity" / "products" / "crumpling.json"
sys.path.insert(0, str(ROOT / "benchmarks"))
from collapse_data import FIXED60, load_collapse  # noqa: E402


def test_decide_on_the_side_of_one_half_and_the_precision_of_the_mean():
    t = np.linspace(100.0, 110.0, 15)
    assert decide(t, np.zeros(15, bool), 0.05).decided  # 0 of 15: below one half
    assert decide(t, np.r_[np.ones(2), np.zeros(13)].astype(bool), 0.05).decided
    half = np.r_[np.ones(8), np.zeros(7)].astype(bool)
    assert not decide(t, half, 0.05).decided  # 8 of 15: either side of one half
    d = decide(t, np.ones(15, bool), 0.05)  # all collapsed, the mean known to 0.6%
    assert d.decided and d.relative_sem < 0.01
    noisy = np.r_[np.full(8, 20.0), np.full(7, 400.0)]
    assert not decide(noisy, np.ones(15, bool), 0.05).decided  # mean known to ~24%


def test_the_exact_interval_is_scipys_binomtest_to_the_bit():
    """The design's interval is the one ``scipy.stats.binomtest(...).proportion_ci(method=
    "exact")`` gives: at 0.95 read from the shipped table for every count a 60-replica
    design can reach, and past it (n = 61, 62) and at 0.9 computed without scipy.stats
    (the NVE jobs record it; a scipy whose construction differs fails here, not in a
    reference that no longer matches)."""
    from scipy import stats

    from springflow.analysis.exact_interval_table import MAX_N

    assert MAX_N == 60
    differ = []
    for n in range(1, 63):
        for k in range(n + 1):
            for conf in ((0.95, 0.9) if n <= 60 else (0.95,)):
                ci = stats.binomtest(k, n).proportion_ci(conf, method="exact")
                if exact_interval(k, n, conf) != (float(ci.low), float(ci.high)):
                    differ.append((k, n, conf))
    assert differ == []
    with pytest.raises(ValueError, match="k=4, n=3"):
        exact_interval(4, 3)
    with pytest.raises(ValueError, match="k=-1, n=3"):
        exact_interval(-1, 3)  # the table would have read LOW[3][-1]


def test_the_interval_table_is_what_its_writer_writes(tmp_path):
    """springflow/analysis/exact_interval_table.py holds the numbers its writer computes
    now, each float exactly: the text apart from the scipy version in its docstring."""
    import re

    from springflow.analysis.sequential import interval_table_source

    shipped = (ROOT / "springflow" / "analysis" / "exact_interval_table.py").read_text()

    def unversioned(text: str) -> str:
        return re.sub(r"with scipy \S+", "with scipy X", text)

    assert unversioned(interval_table_source()) == unversioned(shipped)


def test_a_sequential_nve_job_decides_without_importing_scipy():
    """The modules an NVE job of the sequential design runs (the collapse times, the
    decision) import no scipy at all (its special functions and root finder cost such a
    job about 0.5 s): a fresh interpreter deciding one case."""
    import subprocess

    code = ("import sys, numpy as np\n"
            "from springflow.batches import collapse_of, run_batches\n"
            "from springflow.analysis.sequential import decide\n"
            "d = decide(np.arange(15.0) + 1, np.ones(15, bool), 0.05)\n"
            "assert d.fraction_low > 0.5, d\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy'))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=ROOT)
    assert out.stdout.strip() == "[]"


def test_more_noise_never_decides_a_case_sooner():
    rng = np.random.default_rng(1)
    base = rng.exponential(1.0, 60)
    for spread in (0.05, 0.2, 0.5):
        ns = []
        for scale in (1.0, 2.0, 4.0):
            t = 500.0 * np.exp(spread * scale * np.log(base))
            ns.append(replicas_needed(t, np.ones(60, bool), 60, 15, 0.05)[0])
        assert ns == sorted(ns), ns


def test_batch_sizes_cover_the_design_and_refuse_nonsense():
    assert batch_sizes(60, 15) == [15] * 4
    assert batch_sizes(5, 2) == [2, 2, 1]
    assert batch_sizes(3, 10) == [3]
    with pytest.raises(ValueError, match="positive integers"):
        batch_sizes(60, 0)


def test_a_sequential_scene_without_its_halt_or_with_energies_is_refused():
    sc = {"sequential": {"batch": 2, "precision": 0.05}, "observables": {"rg": 1.0}}
    with pytest.raises(ValueError, match=r"scenes\.x\.sequential needs scenes\.x\.halt_below"):
        check_sequential(sc, "scenes.x")
    with pytest.raises(ValueError, match=r"scenes\.x\.observables = \['energies', 'rg'\]"):
        check_sequential({**sc, "halt_below": 0.25,
                          "observables": {"rg": 1.0, "energies": 1.0}}, "scenes.x")
    check_sequential({**sc, "halt_below": 0.25}, "scenes.x")


@pytest.fixture(scope="module")
def relaxed(tmp_path_factory):
    m = regular(3, 1)
    r = relax(m, workdir=tmp_path_factory.mktemp("relax"))
    assert r.reached
    return SimpleNamespace(positions=r.positions, bonds=m.bonds)


def _frames(path):
    lines, out = Path(path).read_text().splitlines(), {}
    for i, line in enumerate(lines):
        if line == "ITEM: TIMESTEP":
            n = int(lines[i + 3])
            out[int(lines[i + 1])] = np.array([r.split() for r in lines[i + 9:i + 9 + n]],
                                              float)
    return out


def test_every_batch_run_is_the_fixed_design_and_a_decided_case_its_prefix(tmp_path,
                                                                           relaxed):
    """Batches of 2 of a 6-replica design, run by LAMMPS one after the other and merged,
    give the fixed design's collapse times exactly and its R_g and positions to
    round-off (parsed from the files themselves); a case decided after its first batch
    ran the fixed design's first replicas."""
    x, b = relaxed.positions, relaxed.bonds
    R = float(np.sqrt(np.mean(np.sum((x - x.mean(0)) ** 2, axis=1))))
    dist, thr = {"kind": "uniform", "gamma": 0.25}, 0.25
    run = NVERun(dt=0.02, steps=20000, workdir=str(tmp_path / "fixed"),
                 observables={"rg": 20, "frames": 2000}, halt_rg=np.sqrt(thr) * R,
                 retire_rg=np.sqrt(thr) * R, segment_steps=200, label="fixed")
    ens = build_ensemble(x, b, dist, replicas=6, seed=3)
    fixed = run_nve(ens, run)
    sf, gf = read_ave_time_vector(fixed.files["rg"])
    tf, cf = collapse_times(sf * run.dt, (gf[:, :, 0] / R) ** 2, thr)
    assert cf.all()

    never = {"batch": 2, "precision": 1e-9}  # all collapse; the mean is never that sharp
    seq = replace(run, workdir=str(tmp_path / "seq"), label="seq")
    ens_s, res, batches = run_batches(relaxed, dist, 6, 3, "none", seq, never, R, thr)
    assert [bt["replicas"] for bt in batches] == [2, 2, 2]
    assert ens_s.seeds == ens.seeds and np.array_equal(ens_s.velocities, ens.velocities)
    assert not any((tmp_path / "seq" / f"batch{k}").exists() for k in (1, 2, 3))
    ss, gs = read_ave_time_vector(res.files["rg"])
    ts, cs = collapse_times(ss * run.dt, (gs[:, :, 0] / R) ** 2, thr)
    np.testing.assert_array_equal(ts, tf)
    np.testing.assert_array_equal(cs, cf)
    for r, s in enumerate(res.retired_at_step):  # each replica up to its retirement
        upto = ss <= s
        np.testing.assert_allclose(gs[upto, r], gf[: upto.sum(), r], rtol=1e-12, atol=0)
    ff, fs = _frames(fixed.files["frames"]), _frames(res.files["frames"])
    first = min(res.retired_at_step)
    for step in [s for s in ff if s <= first]:
        np.testing.assert_array_equal(fs[step][:, :3], ff[step][:, :3])  # id mol type
        np.testing.assert_allclose(fs[step][:, 3:], ff[step][:, 3:], rtol=0, atol=1e-9)
    assert res.retired_at_step == fixed.retired_at_step or all(
        s is not None for s in res.retired_at_step)
    assert "batch 3 of 3" in Path(res.log).read_text()

    # a 12-replica design in batches of 6: 6 of 6 collapsed (exact interval above one
    # half) with a loose precision decides it after its first batch, the fixed 6
    loose = {"batch": 6, "precision": 10.0}
    one = replace(run, workdir=str(tmp_path / "one"), label="one")
    ens_1, res_1, b1 = run_batches(relaxed, dist, 12, 3, "none", one, loose, R, thr)
    assert len(b1) == 1 and b1[0]["decided"] and ens_1.seeds == ens.seeds
    s1, g1 = read_ave_time_vector(res_1.files["rg"])
    t1, _ = collapse_times(s1 * run.dt, (g1[:, :, 0] / R) ** 2, thr)
    np.testing.assert_array_equal(t1, tf)


def _verdicts(readings: dict) -> dict:
    """The crumpling claims' verdicts and interval widths from a replay's readings."""
    from springflow.products.tables import bootstrap_reading
    from springflow.report.bands import band
    from springflow.report.base import verdict

    out = {}
    for g, paper in (("0.13", 1500.0), ("0.16", 300.0)):
        t = readings["tau_c"][g]
        out[f"tau_c_{g}"] = (verdict(t["mean"], paper, band("about"), t["sem"])[0],
                             4 * t["sem"])
    r = readings["gamma_c_ratio"]  # judged as the report judges it: on its own interval
    u, iv = bootstrap_reading(r["ratio"], r["low"], r["high"], r["mc_interval"])
    out["ratio"] = (verdict(r["ratio"], 1.2, band("larger by"), u, own_interval=iv)[0],
                    iv[1] - iv[0])
    for fam, paper in (("amorphous", 0.04), ("regular", 0.048)):
        s, g = np.sqrt(1 / 6), readings["family_gamma_c"][fam]
        u, iv = bootstrap_reading(g, *readings["family_interval"][fam],
                                  readings["family_mc_interval"][fam])
        out[f"strain_{fam}"] = (verdict(s * g, paper, band("= (two figures)"), s * u,
                                        own_interval=[s * x for x in iv])[0],
                                s * (iv[1] - iv[0]))
    return out


def test_the_design_keeps_the_verdicts_and_intervals_of_the_fixed_60_replicas():
    """Replayed on the fixed 60-replica record's collapse times (the last reference made
    with the fixed design; a sequential case's replicas are the fixed design's first ones:
    the test above), the paper config's design (batches of 15, precision 5%) gives every
    crumpling claim's verdict unchanged with an interval at most 1.2 times the fixed
    design's, for at most 60% of its atom-time."""
    from sequential_replay import replay

    collapse = load_collapse(FIXED60)
    assert {len(c["tau_c_by_reading"]["0.25"]["times"]) for c in collapse} == {60}
    out = replay(collapse, 15, 0.05, 10.0)
    fixed, seq = _verdicts(out["fixed"]), _verdicts(out["sequential"])
    for key, (v, width) in fixed.items():
        assert seq[key][0] == v, (key, v, seq[key])
        assert seq[key][1] <= 1.2 * width, (key, width, seq[key][1])
    assert out["atom_time_ratio"] < 0.6


@pytest.mark.skipif(not REFERENCE.is_file(), reason="no shipped reference")
def test_the_shipped_reference_ran_the_replicas_the_design_decides(root):
    """Every (network, Gamma) of the shipped reference's crumpling scenes stopped where
    the design's rule, applied to its own collapse times (read from the product), first
    says decided, or ran every replica of its scene: no case stopped early or ran on."""
    from springflow.reference import paper_config

    cfg = paper_config(root)
    rows = json.loads(REFERENCE.read_text())["collapse"]
    assert rows
    for row in rows:
        sc = cfg["scenes"][row["run"].split("/")[1]]
        seq, R = sc["sequential"], int(sc["replicas"])
        rd = row["tau_c_by_reading"][f"{sc['halt_below']:g}"]
        t, ok = np.asarray(rd["times"], float), ~np.asarray(rd["censored"], bool)
        n = len(t)
        assert n == row["replicas"]
        ends = np.cumsum(batch_sizes(R, int(seq["batch"])))
        assert n in ends, (row["run"], n)
        for m in ends[ends <= n]:
            d = decide(t[:m], ok[:m], float(seq["precision"]))
            assert d.decided == (m == n) or (m == n == R), (row["run"], m, n, d)
