"""config.paper.yaml holds only what differs from config.yaml, merged as Snakemake merges
``--configfile`` files; the merged configuration is valid."""

import re

import pytest
import yaml
from conftest import snakemake
from snakemake.utils import validate

from springflow.config import check_config, merged_config


def _leaves(d, path=()):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from _leaves(v, (*path, k))
        else:
            yield (*path, k), v


def test_paper_config_holds_only_differences(root):
    base = yaml.safe_load((root / "config.yaml").read_text())
    paper = yaml.safe_load((root / "config.paper.yaml").read_text())
    for path, value in _leaves(paper):
        node = base
        for k in path:
            node = node.get(k, {}) if isinstance(node, dict) else {}
        assert node != value, f"config.paper.yaml repeats config.yaml at {'.'.join(path)}"


def test_merged_paper_config_is_valid_and_merges_like_snakemake(root):
    cfg = merged_config(root / "config.yaml", root / "config.paper.yaml")
    base = yaml.safe_load((root / "config.yaml").read_text())
    # nested mappings merge: a scene the paper config does not name is config.yaml's
    assert cfg["scenes"]["energy_ratio_nomom"] == base["scenes"]["energy_ratio_nomom"]
    # a key the paper config sets replaces, its siblings stay
    assert cfg["scenes"]["crumpling"]["replicas"] == 60
    assert cfg["scenes"]["crumpling"]["halt_below"] == base["scenes"]["crumpling"]["halt_below"]
    # lists are replaced, not joined
    assert cfg["scenes"]["crumpling"]["disturbance"]["gamma"][0] == 0.1
    assert len(cfg["stress_free_study"]["seeds"]) == 20
    validate(cfg, str(root / "workflow/schemas/config.schema.yaml"))
    check_config(cfg)


def test_predict_cost_merges_the_configs_and_prices_relaxations(root, tmp_path):
    """benchmarks/predict_cost.py: the paper config merged onto config.yaml has more NVE
    atom-steps than config.yaml alone; relaxations priced from measured benchmarks (a
    measured network costs what it cost, others the per-particle median of their kind)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("predict_cost",
                                                  root / "benchmarks" / "predict_cost.py")
    pc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(pc)
    base = merged_config(root / "config.yaml")
    paper = merged_config(root / "config.yaml", root / "config.paper.yaml")
    assert sum(r["atom_steps"] for r in pc.atom_steps(paper)) > \
        sum(r["atom_steps"] for r in pc.atom_steps(base))
    bench = tmp_path / "benchmarks" / "minimize"
    bench.mkdir(parents=True)
    for name, wall in (("amorphous_n100_s1", 2.0), ("amorphous_n200_s1", 4.0),
                       ("regular_p7_q0", 5.0)):
        (bench / f"{name}.tsv").write_text(f"s\th:m:s\n{wall}\t0:00:0{int(wall)}\n")
    measured = pc.calibration(tmp_path)
    assert measured == {"amorphous_n100_s1": 2.0, "amorphous_n200_s1": 4.0,
                        "regular_p7_q0": 5.0}
    cfg = {"networks": {}, "relaxation": {"multistart_max_V": 500},
           "stress_free_study": {"sizes": [100, 400], "seeds": [1]}}
    secs, guessed = pc.predict_relaxations(cfg, measured)
    # n100_s1 measured (2 s); n400_s1 at the amorphous multi-start median of 0.02 s a particle
    assert guessed == ["amorphous_n400_s1"] and secs == pytest.approx(2.0 + 0.02 * 400)
    # with the force-free stop in scope for V >= 150: n100_s1 keeps its measured cost; the
    # calibration's n200_s1 ran with the stop (its record says so), so n400_s1 is priced
    # from it alone (0.02 s a particle); had n200_s1 run without it, the stop's regime
    # would have no measurement and the family's would price it
    import json
    stopped = tmp_path / "relaxed" / "amorphous_n200_s1"
    stopped.mkdir(parents=True)
    (stopped / "relax.json").write_text(json.dumps({"strategy": {"force_free_below": 1e-13}}))
    assert pc.calibration_stops(tmp_path) == {"amorphous_n200_s1": True}
    cfg["relaxation"].update(force_free_below=1e-13, force_free_kinds=["amorphous"],
                             force_free_min_V=150)
    measured["amorphous_n200_s1"] = 1.0  # 0.005 s a particle with the stop
    secs, guessed = pc.predict_relaxations(cfg, measured, pc.calibration_stops(tmp_path))
    assert guessed == ["amorphous_n400_s1"] and secs == pytest.approx(2.0 + 0.005 * 400)
    secs, _ = pc.predict_relaxations(cfg, measured, {})  # n200_s1 measured without it
    assert secs == pytest.approx(2.0 + 0.0125 * 400)  # the family's median (0.02, 0.005)


def test_predict_cost_prices_halting_crumpling_jobs(root):
    """A halting job runs until its last replica crosses the halt threshold: the expected
    fraction of its window is E[min(max of R collapse times, window)] / window, drawn from
    an earlier run's collapse times of the family at the nearest Gamma at or below."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("predict_cost",
                                                  root / "benchmarks" / "predict_cost.py")
    pc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(pc)

    def row(gamma, times, censored, family="regular"):
        return {"family": family, "gamma": gamma,
                "tau_c_by_reading": {"0.25": {"times": times, "censored": censored}}}

    rows = [row(0.1, [1000.0] * 4, [True] * 4), row(0.2, [100.0] * 4, [False] * 4),
            row(0.15, [100.0, 300.0], [False, False])]
    f = pc.expected_halt_fraction
    assert f(rows, "regular", 0.1, 60, 1000.0, "0.25") == pytest.approx(1.0)
    assert f(rows, "regular", 0.25, 60, 1000.0, "0.25") == pytest.approx(0.1, abs=1e-3)
    # the nearest Gamma below: 0.15 for 0.17; 60 draws of {100, 300}: the max is 300
    assert f(rows, "regular", 0.17, 60, 1000.0, "0.25") == pytest.approx(0.3, abs=1e-3)
    # one replica of two: the max of 1 draw, mean of 100 and 300
    assert f(rows, "regular", 0.17, 1, 1000.0, "0.25") == pytest.approx(0.2, abs=2e-3)
    # nothing known below this Gamma, or for this family
    assert f(rows, "regular", 0.05, 60, 1000.0, "0.25") is None
    assert f(rows, "amorphous", 0.2, 60, 1000.0, "0.25") is None


def test_predict_cost_prices_each_halting_job_from_the_first_source_that_knows_it(root):
    """A calibration run that knows only some halting cases prices those; the next source
    prices the rest, and a case no source knows runs its whole window, each row naming
    what priced it (a default run's crumpling.json knows none of the paper's cases, and
    every halting job had been priced in full without a word)."""
    import importlib.util

    from springflow.config import merged_config

    spec = importlib.util.spec_from_file_location("predict_cost",
                                                  root / "benchmarks" / "predict_cost.py")
    pc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(pc)
    cfg = merged_config(root / ".test" / "config.yaml")
    cfg["scenes"] = {k: cfg["scenes"][k] for k in ("crumple_dt", "ratio")}
    sc = cfg["scenes"]["crumple_dt"]  # r20, halting, retiring, Gamma 0.3 and 0.6

    def row(gamma, t, family="regular"):
        return {"family": family, "name": "r20", "gamma": gamma, "tau_c_by_reading": {
            f"{sc['halt_below']:g}": {"times": [t] * 3, "censored": [False] * 3}}}

    rows = pc.atom_steps(cfg, [("cal", [row(0.6, 6.0)]), ("fixed", [row(0.3, 30.0)])])
    halting = {r["case"]: r for r in rows if r["halting"]}
    assert all(not r["halting"] and r["priced_from"] is None and r["fraction"] == 1.0
               for r in rows if r["scene"] == "ratio")
    assert halting["gamma0.6"]["priced_from"] == "cal"
    # Gamma 0.3: the calibration has nothing at or below it, the second source has
    assert halting["gamma0.3"]["priced_from"] == "fixed"
    assert 0 < halting["gamma0.3"]["fraction"] < 1 and halting["gamma0.3"][
        "atom_steps"] < halting["gamma0.3"]["upper_bound_atom_steps"]
    assert halting["gamma0.6"]["fraction"] < halting["gamma0.3"]["fraction"]
    lines = pc.pricing_lines(rows, 1e7)
    assert "2 halting crumpling jobs" in lines[0]
    assert any(line.strip().startswith("1 priced from cal") for line in lines)
    # nothing known of the amorphous family: in full, and said so
    none = pc.atom_steps(cfg, [("cal", [row(0.3, 30.0, family="amorphous")])])
    assert all(r["priced_from"] is None and r["fraction"] == 1.0 for r in none)
    assert "2 priced in full, nothing known of them" in "\n".join(pc.pricing_lines(none, 1e7))
    # the default chain ends with the fixed 60-replica record, an explicit file stands alone
    chain = pc.collapse_sources(None, root / "nothere")
    assert [lbl for lbl, _ in chain] == ["benchmarks/data/fixed60-crumpling-collapse.json.gz"]
    assert [lbl for lbl, _ in pc.collapse_sources(root / "benchmarks" / "data" /
                                                  "fixed60-crumpling-collapse.json.gz",
                                                  None)] == [str(pc.FIXED60)]


def _fake_run(run, cfg, nve_jobs, rules, wall):
    """A finished run's files as predict_cost reads them: NVE logs and benchmarks, the
    validated config, a Snakemake log with each job's start and end, time.txt."""
    import datetime

    res = run / "results"
    (res / "configs").mkdir(parents=True)
    (res / "configs" / "abc.yaml").write_text(yaml.safe_dump(cfg))
    lines, t0, jid = [], datetime.datetime(2026, 12, 15, 3, 0, 0), 0

    def stamp(t):
        return f"[{(t0 + datetime.timedelta(seconds=t)).strftime('%a %b %d %H:%M:%S %Y')}]"

    for scene, net, case, atoms, steps, loop, job_wall in nve_jobs:
        d = res / scene / net / case / "lammps"
        d.mkdir(parents=True)
        (d / "nve.log").write_text(f"Loop time of {loop} on 1 procs for {steps} steps with "
                                   f"{atoms} atoms\n")
        b = res / "benchmarks" / "nve" / scene / net
        b.mkdir(parents=True, exist_ok=True)
        (b / f"{case}.tsv").write_text(f"s\th:m:s\n{job_wall}\t0:00:01\n")
        rules.append(("nve", job_wall))
    for rule, w in rules:
        if rule.startswith("minimize:"):
            b = res / "benchmarks" / "minimize"
            b.mkdir(parents=True, exist_ok=True)
            (b / f"{rule.split(':')[1]}.tsv").write_text(f"s\th:m:s\n{w}\t0:00:01\n")
            rule = "minimize"
        jid += 1
        lines += [stamp(0), f"rule {rule}:", f"    jobid: {jid}", stamp(w),
                  f"Finished jobid: {jid} (Rule: {rule})"]
    log = run / ".snakemake" / "log"
    log.mkdir(parents=True)
    (log / "2026-12-15T030000.000000.snakemake.log").write_text("\n".join(lines) + "\n")
    (run / "time.txt").write_text("User time (seconds): 10.0\nSystem time (seconds): 1.0\n"
                                  f"Elapsed (wall clock) time (h:mm:ss or m:ss): 0:{wall}\n")


def test_predict_workflow_returns_its_calibration_run_and_scales(root, tmp_path):
    """Priced on the run it was calibrated on, the whole-workflow model gives back that
    run's wall time (every stage at its measured cost, the NVE fixed cost's least-squares
    residuals summing to zero); twice the replicas doubles the NVE loops; a product's cost
    follows the replica-cases it reads."""
    import copy
    import importlib.util

    spec = importlib.util.spec_from_file_location("predict_cost",
                                                  root / "benchmarks" / "predict_cost.py")
    pc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(pc)
    sc = {"networks": ["regular_p7_q0", "regular_p2_q0", "regular_p5_q0"], "replicas": 2,
          "duration": 10.0,
          "dt": 0.01, "disturbance": {"kind": "uniform", "gamma": [0.1]}}
    cfg = {"networks": {}, "scenes": {"speeds": sc}, "speeds": {"scene": "speeds"}}
    # V = 492, 42 and 252, 2 replicas, 1000 steps; loops at 1e7 atom-steps/s; outside the
    # loop 1 s + 1e-4 s per atom plus residuals orthogonal to (1, atoms)
    jobs = [("speeds", "regular_p7_q0", "gamma0.1", 984, 1000, 0.0984, 0.0984 + 1.0984 + 0.21),
            ("speeds", "regular_p2_q0", "gamma0.1", 84, 1000, 0.0084, 0.0084 + 1.0084 + 0.24),
            ("speeds", "regular_p5_q0", "gamma0.1", 504, 1000, 0.0504, 0.0504 + 1.0504 - 0.45)]
    run = tmp_path / "run"
    _fake_run(run, cfg, jobs, [("speeds", 4.0), ("build_mesh", 3.0), ("build_mesh", 1.0),
                               ("minimize:regular_p7_q0", 2.0), ("minimize:regular_p2_q0", 1.0),
                               ("minimize:regular_p5_q0", 1.0)],
              wall=9)
    same = pc.predict_workflow(cfg, cfg, run, None)
    assert same["job_seconds"] == pytest.approx(same["calibration_job_seconds"])
    assert same["wall_seconds"] == pytest.approx(9.0)
    assert same["nve_fixed_seconds"]["intercept"] == pytest.approx(1.0)
    assert same["workflow_rate_atom_steps_per_s"] == pytest.approx(1e7)
    assert same["nve_fixed_seconds"]["per_atom"] == pytest.approx(1e-4)
    bigger = copy.deepcopy(cfg)
    bigger["scenes"]["speeds"]["replicas"] = 4
    more = pc.predict_workflow(bigger, cfg, run, None)["stage_job_seconds"]
    base = same["stage_job_seconds"]
    atoms = 984 + 84 + 504
    assert more["nve"] - base["nve"] == pytest.approx(atoms * 1000 / 1e7 + 1e-4 * atoms)
    assert more["speeds"] == pytest.approx(2 * base["speeds"])
    assert more["build_mesh"] == pytest.approx(base["build_mesh"])


def _reduced_paper_config(root) -> dict:
    """config.paper.yaml merged onto config.yaml, its crumpling scenes cut to a few Gamma,
    six replicas and short windows: two regular and two amorphous networks of the same two
    sizes (V = 492 and 572), as the paper config's size-matched families."""
    cfg = merged_config(root / "config.yaml", root / "config.paper.yaml")
    short = {"replicas": 6, "duration": 300.0, "disturbance": {
        "kind": "uniform", "gamma": [0.18, 0.22, 0.3]}}
    sc = cfg["scenes"]
    for name in ("crumpling", "crumpling_dt"):
        sc[name].update(short, networks=["regular_7_0"])
    sc["crumpling_family"].update(short, networks=["regular_p7_q1"])
    sc["crumpling_amorphous"].update(short, networks=["amorphous_n492_s1", "amorphous_n572_s1"])
    sc["crumpling_amorphous"]["disturbance"] = {"kind": "uniform", "gamma": [0.14, 0.18, 0.22]}
    del sc["crumpling_amorphous_large"]
    cfg["crumpling"]["scenes"] = ["crumpling", "crumpling_amorphous", "crumpling_family"]
    cfg["crumpling"]["snapshot_gamma"] = 0.22
    return cfg


@pytest.mark.lammps
def test_a_reduced_paper_config_makes_the_paper_configs_new_fields(root, tmp_path):
    """The crumpling product of the paper config's shape (size-matched families of two
    networks each, retirement on), on a few Gamma: the family ratio with networks of both
    families, its pairs and per-family intervals; retired replicas recorded and masked."""
    import json
    import sys

    cfg = _reduced_paper_config(root)
    validate(cfg, str(root / "workflow/schemas/config.schema.yaml"))
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(tmp_path, root, "results/figures/crumpling.json")
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = json.loads((tmp_path / "results/figures/crumpling.json").read_text())
    fr = out["gamma_c_family_ratio"]
    assert fr["size_matched"] and not fr["single_network"]
    assert sorted(fr["networks"]["amorphous"]) == ["amorphous_n492_s1", "amorphous_n572_s1"]
    assert len(fr["networks"]["regular"]) == 2 and fr["left_out"] == []
    assert [p["V"] for p in fr["pairs"]] == [492, 572]
    assert set(fr["family_interval"]) == {"regular", "amorphous"}
    assert 0 <= fr["bootstrap_failed_fraction"] <= 1
    runs = [json.loads(f.read_text()) for f in (tmp_path / "results").glob(
        "crumpling*/*/*/run.json")]
    assert runs and all(r["retired_at_step"] is not None for r in runs)
    assert sum(r["retired_replicas"] for r in runs) > 0
    # the after-collapse share is measured from the R_g files themselves
    sys.path.insert(0, str(root / "benchmarks"))
    from after_collapse import main

    share = main(tmp_path / "results")
    assert share["integrated"] > 0 and 0 <= share["after_collapse_fraction"] < 0.2


def _predict(root, *args, cwd=None):
    import subprocess
    import sys

    return subprocess.run([sys.executable, str(root / "benchmarks" / "predict_cost.py"),
                           *map(str, args)], capture_output=True, text=True, cwd=cwd or root)


def test_predict_cost_prices_the_workflow_the_file_names(root, tmp_path):
    """`.test/config.yaml` is priced alone (its folder's config.yaml is itself), as
    `snakemake --directory .test` runs it: its own NVE job count, never a job of the
    repository's config.yaml (4416eec merged config.yaml under every file: 187 jobs)."""
    from springflow.scenes import scene_cases

    small = yaml.safe_load((root / ".test" / "config.yaml").read_text())
    jobs = sum(len(sc["networks"]) * len(scene_cases(sc)) for sc in small["scenes"].values())
    proc = _predict(root, ".test/config.yaml", "1e7")
    assert proc.returncode == 0, proc.stderr
    assert re.search(rf"^{jobs} NVE jobs", proc.stdout, re.M), proc.stdout
    big = re.search(r"largest job: (\w+)/", proc.stdout).group(1)
    assert big in small["scenes"]
    # an overlay beside a config.yaml is merged onto it
    paper = _predict(root, "config.paper.yaml", "1e7")
    assert paper.returncode == 0 and int(paper.stdout.split(" NVE jobs")[0].split()[-1]) > jobs


@pytest.mark.parametrize("args, message", [
    ((), "the following arguments are required: config"),
    (("nope.yaml",), "nope.yaml: no such file or folder"),
    (("config.yaml", "abc"), "'abc' is not a number of atom-steps per second"),
    (("config.yaml", "-5"), "the rate must be a positive number|expected one argument"),
    (("dup.yaml",), "duplicate key 'scenes'"),
])
def test_predict_cost_answers_a_user_error_in_one_line(root, tmp_path, args, message):
    (tmp_path / "dup.yaml").write_text("scenes: {}\nscenes: {}\n")
    args = [str(tmp_path / a) if a == "dup.yaml" else a for a in args]
    proc = _predict(root, *args)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr
    assert re.search(message, proc.stderr), proc.stderr


def test_nve_fixed_cost_reads_lammps_start_up_from_its_logs(root, tmp_path, monkeypatch):
    """benchmarks/nve_fixed_cost.py: a job's loops, LAMMPS starts and segments, and the
    read_data and special-neighbour seconds LAMMPS printed, from lines as LAMMPS writes
    them (the build inside read_data apart from the rebuild by special_bonds after it)."""
    import importlib.util
    import json

    monkeypatch.syspath_prepend(str(root / "benchmarks"))  # its workflow_share
    spec = importlib.util.spec_from_file_location("nve_fixed_cost",
                                                  root / "benchmarks" / "nve_fixed_cost.py")
    fc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fc)
    job = tmp_path / "crumpling" / "net" / "gamma0.1"
    (job / "lammps").mkdir(parents=True)
    (job / "run.json").write_text(json.dumps({"provenance": {"wall_seconds": 3.0,
                                                             "atom_steps": 100}}))
    (job / "lammps" / "nve.log").write_text(
        "Finding 1-2 1-3 1-4 neighbors ...\n  special bond factors lj:    0        0        0\n"
        "    36 = max # of special neighbors\n  special bonds CPU = 0.068 seconds\n"
        "  read_data CPU = 0.344 seconds\n\nspecial_bonds   lj/coul 1.0 1.0 1.0\n"
        "Finding 1-2 1-3 1-4 neighbors ...\n  special bonds CPU = 0.007 seconds\n"
        "Loop time of 1.5 on 1 procs for 250 steps with 19080 atoms\n\n"
        "Loop time of 0.25 on 1 procs for 250 steps with 19080 atoms\n\n"
        "Total wall time: 0:00:03\n")
    b = tmp_path / "benchmarks" / "nve" / "crumpling" / "net"
    b.mkdir(parents=True)
    (b / "gamma0.1.tsv").write_text("s\th:m:s\n3.5\t0:00:03\n")
    [j] = fc.jobs(tmp_path)
    assert j["loops"] == pytest.approx(1.75) and j["wall"] == 3.5 and j["lammps"] == 3.0
    assert (j["starts"], j["segments"]) == (1, 2)
    assert j["read_data"] == pytest.approx(0.344)
    assert j["special_in_read"] == pytest.approx(0.068)
    assert j["special_after"] == pytest.approx(0.007)


def test_breakdown_sums_every_rules_benchmark_files(root, tmp_path):
    """benchmarks/breakdown.py: jobs, wall and CPU seconds by rule and by NVE scene from
    the benchmark files of a run, with the atom-steps its run records hold."""
    import importlib.util
    import json

    spec = importlib.util.spec_from_file_location("breakdown",
                                                  root / "benchmarks" / "breakdown.py")
    bd = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bd)
    head = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
    files = {"nve/ratio/net/gamma0.1.tsv": (2.0, 1.5), "nve/ratio/net/gamma0.2.tsv": (3.0, 2.5),
             "products/energy_ratio.tsv": (1.0, 0.8), "minimize/net.tsv": (4.0, 3.0)}
    for rel, (s, cpu) in files.items():
        p = tmp_path / "benchmarks" / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(head + f"{s}\t0:00:0{int(s)}\t1\t1\t1\t1\t0\t0\t50\t{cpu}\n")
    run = tmp_path / "ratio" / "net" / "gamma0.1" / "run.json"
    run.parent.mkdir(parents=True)
    run.write_text(json.dumps({"provenance": {"atom_steps": 1000}}))
    b = bd.breakdown(tmp_path)
    assert b["jobs"] == 4 and b["cpu_s"] == pytest.approx(7.8)
    assert b["by_rule"]["nve"]["jobs"] == 2 and b["by_rule"]["nve"]["wall_s"] == 5.0
    assert b["by_rule"]["product energy_ratio"]["cpu_s"] == pytest.approx(0.8)
    assert b["by_scene"]["ratio"]["atom_steps"] == 1000
    assert list(b["by_rule"]) == ["nve", "minimize", "product energy_ratio"]  # by CPU


def test_breakdown_attributes_nve_jobs_to_the_products_that_read_them(root):
    """By product: a product's own job, plus each NVE job's CPU split equally among the
    products whose inputs hold its run; other stages are shared upstream."""
    import importlib.util

    from springflow.config import merged_config
    from springflow.products import PRODUCTS

    spec = importlib.util.spec_from_file_location("breakdown",
                                                  root / "benchmarks" / "breakdown.py")
    bd = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bd)
    cfg = merged_config(str(root / ".test/config.yaml"))
    readers = {}
    for name in ("energy_ratio", "crumpling"):
        for paths in PRODUCTS[name].inputs(cfg).values():
            for p in paths:
                readers.setdefault(p, set()).add(name)
    only = next(p for p, r in readers.items() if r == {"energy_ratio"} and p.endswith("run.json"))
    rows = [{"rule": "nve", "run": only, "cpu_s": 2.0, "atom_steps": 10},
            {"rule": "product energy_ratio", "cpu_s": 1.0, "atom_steps": 0},
            {"rule": "minimize", "cpu_s": 3.0, "atom_steps": 0}]
    b = bd.by_product(root, rows, cfg, 6.0)
    assert b["energy_ratio"]["cpu_s"] == pytest.approx(3.0)
    assert b["energy_ratio"]["nve_jobs"] == 1 and b["energy_ratio"]["atom_steps"] == 10
    assert b["upstream (shared)"]["cpu_s"] == pytest.approx(3.0)
    assert b["energy_ratio"]["cpu_share"] == pytest.approx(0.5)



def test_the_crumpling_scenes_run_the_sequential_design(root):
    """Every crumpling scene of the paper config, the dt check's included, runs its 60
    replicas in the sequential design (docs/methods.md), and nothing else does."""
    from springflow.products.crumpling import options

    cfg = merged_config(root / "config.yaml", root / "config.paper.yaml")
    crumpling = {*cfg["crumpling"]["scenes"], options(cfg)["dt_check"]["scene"]}
    assert {s for s, sc in cfg["scenes"].items() if sc.get("sequential")} == crumpling
    assert all(cfg["scenes"][s]["sequential"] == {"batch": 15, "precision": 0.05}
               and cfg["scenes"][s]["replicas"] == 60 for s in crumpling)


def test_grouping_pairs_each_jobs_benchmark_with_its_own_lammps_logs(root, tmp_path,
                                                                    monkeypatch):
    """benchmarks/grouping.py: a job's work is the loop time of the LAMMPS logs in its own
    working directory (by layout's patterns, logs in subfolders included), not another
    job's; a stage that keeps no working directory reports no loops rather than zero."""
    import importlib.util

    monkeypatch.syspath_prepend(str(root / "benchmarks"))
    spec = importlib.util.spec_from_file_location("grouping",
                                                  root / "benchmarks" / "grouping.py")
    gr = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gr)
    head = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
    res = tmp_path / "results"
    bench = {"nve/ratio/net/gamma0.1.tsv": 2.0, "nve/ratio/net/gamma0.2.tsv": 3.0,
             "minimize/net.tsv": 4.0, "relax_path/net/sd_dl1e-07.tsv": 5.0}
    for rel, s in bench.items():
        p = res / "benchmarks" / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(head + f"{s}\t0:00:0{int(s)}\t1\t1\t1\t1\t0\t0\t50\t1\n")
    logs = {"ratio/net/gamma0.1/lammps/nve.log": "Loop time of 0.5 on 1 procs for 10 steps\n"
            "x\nLoop time of 0.25 on 1 procs for 10 steps\n",
            "ratio/net/gamma0.2/lammps/seg/nve.log": "Loop time of 1.5 on 1 procs for 9 steps\n",
            "relaxed/net/lammps/attempt0.log": "Loop time of 3 on 1 procs for 5 steps\n"}
    for rel, text in logs.items():
        p = res / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    got = {r["name"]: (r["rule"], r["wall"], r["loops"]) for r in gr.jobs(res)}
    assert got == {"nve/ratio/net/gamma0.1.tsv": ("nve", 2.0, 0.75),
                   "nve/ratio/net/gamma0.2.tsv": ("nve", 3.0, 1.5),
                   "minimize/net.tsv": ("minimize", 4.0, 3.0),
                   "relax_path/net/sd_dl1e-07.tsv": ("relax_path", 5.0, None)}
    lines = gr.table(gr.jobs(res), start=1.0)
    nve = next(x for x in lines if x.startswith("| nve |"))
    assert "| 2 | 5.0 | 2.2 | 2.8 |" in nve and nve.endswith("| 1.0 s (20.0%) |")
    assert "logs not kept" in next(x for x in lines if x.startswith("| relax_path |"))
