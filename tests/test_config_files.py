"""Config files read safely and config errors as one line: alias bombs and recursive
aliases refused before anything walks the values, merge keys taken, schema errors leading
with the key path (nearest key, the YAML 1.1 number trap), and no traceback from Snakemake."""

import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import snakemake

from springflow.configfiles import check_config_files, check_schema

SCHEMA = "workflow/schemas/config.schema.yaml"


def _bomb(path: Path, levels: int, width: int = 10) -> Path:
    lines = [f"a0: &a0 [{', '.join(['1'] * width)}]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * width)}]" for i in range(1, levels)]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_alias_bomb_refused_without_expanding_it(tmp_path):
    """12 levels x 10 expand to 1e12 values: counted on the shared nodes (linear in the
    file), never built; a subprocess with a time limit shows it does not hang."""
    p = _bomb(tmp_path / "bomb.yaml", 12)
    code = ("import sys; from springflow.configfiles import check_config_files\n"
            f"try:\n    check_config_files([{str(p)!r}])\n"
            "except ValueError as e:\n    print(e); sys.exit(3)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 3, proc.stderr
    assert "holds 1.23e+12 values, aliases expanded" in proc.stdout and str(p) in proc.stdout


def test_recursive_alias_and_small_aliases(tmp_path):
    rec = tmp_path / "rec.yaml"
    rec.write_text("a: &x [1, *x]\n")
    with pytest.raises(ValueError, match="recursive alias"):
        check_config_files([rec])
    ok = _bomb(tmp_path / "ok.yaml", 3)  # 1000 values: an alias used as intended
    check_config_files([ok])


def test_merge_keys_are_taken_and_duplicates_still_refused(tmp_path):
    p = tmp_path / "merge.yaml"
    p.write_text("base: &b {x: 1}\nother:\n  <<: *b\n  y: 2\n")
    check_config_files([p])
    assert yaml.safe_load(p.read_text())["other"] == {"x": 1, "y": 2}
    d = tmp_path / "dup.yaml"
    d.write_text("base: &b {x: 1}\nother:\n  <<: *b\n  y: 2\n  y: 3\n")
    with pytest.raises(ValueError, match=r"dup.yaml: duplicate key 'y' at line 5"):
        check_config_files([d])
    with pytest.raises(ValueError, match=r"config file .*missing.yaml: No such file"):
        check_config_files([tmp_path / "missing.yaml"])


def _config(root):
    return yaml.safe_load((root / "config.yaml").read_text())


def test_schema_errors_lead_with_the_key_and_suggest(root):
    cfg = _config(root)
    cfg["relaxation"]["dl_cc"] = cfg["relaxation"].pop("dl_c", 1e-10)
    with pytest.raises(ValueError) as info:
        check_schema(cfg, root / SCHEMA)
    msg = str(info.value)
    assert msg.startswith("relaxation.dl_cc: unknown key; did you mean 'dl_c'?"), msg
    assert "\n" not in msg and len(msg) < 600
    cfg = _config(root)
    cfg["relaxation"]["dl_c"] = "1e-3"  # what YAML 1.1 makes of 1e-3
    with pytest.raises(ValueError) as info:
        check_schema(cfg, root / SCHEMA)
    assert str(info.value).startswith("relaxation.dl_c = '1e-3':")
    assert "YAML 1.1 reads '1e-3' as a string" in str(info.value)
    check_schema(_config(root), root / SCHEMA)


@pytest.mark.workflow
def test_snakemake_prints_one_line_for_a_config_error(tmp_path, root):
    cfg = _config(root)
    cfg["shapes"]["networkz"] = cfg["shapes"].pop("networks")
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(tmp_path, root, "-n", cores=1, timeout=300)
    assert proc.returncode == 1
    err = [ln for ln in proc.stderr.splitlines() if "profile" not in ln]
    assert err == ["springflow config error: shapes.networkz: unknown key; did you mean "
                   "'networks'? (allowed here: networks, relaxation_paths)"], proc.stderr


@pytest.mark.parametrize("overlay", ["config.seeds.yaml", "config.continuation.yaml"])
def test_the_recorded_overlays_validate_and_change_what_they_say(root, overlay):
    """The overlays behind docs/seed-robustness.json and docs/stress-free-scale.json merge
    onto config.yaml into a valid config that differs from it; the continuation overlay's
    targets are the two continuation methods at each of its sizes, 20 networks per V."""
    from springflow.config import merged_config
    from springflow.stress_free_scale import METHODS, targets

    base = merged_config(root / "config.yaml")
    cfg = merged_config(root / "config.yaml", root / overlay)
    check_schema(cfg, root / SCHEMA)
    assert cfg != base
    if overlay == "config.continuation.yaml":
        st = cfg["stress_free_study"]
        assert len(st["seeds"]) == 20 and max(st["method_sizes"]) == 1472
        assert len(targets(cfg)) == len(METHODS) * len(st["method_sizes"])
