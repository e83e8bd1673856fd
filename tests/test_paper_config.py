"""config.paper.yaml holds only what differs from config.yaml, merged as Snakemake merges
``--configfile`` files; the merged configuration is valid."""

import pytest
import yaml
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
    assert cfg["scenes"]["crumpling"]["dt"] == base["scenes"]["crumpling"]["dt"]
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
    # nothing known below this Gamma, or for this family: the full window
    assert f(rows, "regular", 0.05, 60, 1000.0, "0.25") == 1.0
    assert f(rows, "amorphous", 0.2, 60, 1000.0, "0.25") == 1.0
