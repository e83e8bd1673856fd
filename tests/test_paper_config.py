"""config.paper.yaml holds only what differs from config.yaml, merged as Snakemake merges
``--configfile`` files; the merged configuration is valid."""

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
