"""Every default in one place: the schema's defaults are springflow.defaults, key for key."""

import dataclasses

import yaml

from springflow.defaults import DEFAULTS
from springflow.relax import RelaxStrategy

SCHEMA = "workflow/schemas/config.schema.yaml"


def _schema_defaults(root) -> dict:
    schema = yaml.safe_load((root / SCHEMA).read_text())
    out = {}
    for name, sec in schema["properties"].items():
        props = sec.get("properties", {})
        found = {k: v["default"] for k, v in props.items() if "default" in v}
        if found:
            out[name] = found
    scene = schema["properties"]["scenes"]["additionalProperties"]["properties"]
    out["scene"] = {k: v["default"] for k, v in scene.items() if "default" in v}
    return out


def test_schema_defaults_are_the_defaults_module(root):
    assert _schema_defaults(root) == DEFAULTS


def test_relax_strategy_defaults_come_from_the_defaults_module():
    fields = {f.name: f.default for f in dataclasses.fields(RelaxStrategy)}
    for key, value in DEFAULTS["relaxation"].items():
        if key == "accept_unconverged":  # a workflow choice, not a strategy field
            continue
        assert fields[key] == (tuple(value) if isinstance(value, list) else value), key


def _properties(node, path=()):
    """(dotted key path, its schema) of every property of a schema, through objects,
    maps (``*``), list items and the if/then branches of a kind."""
    if not isinstance(node, dict):
        return
    for k, v in (node.get("properties") or {}).items():
        yield ".".join((*path, k)), v
        yield from _properties(v, (*path, k))
    for key in ("additionalProperties", "items"):
        yield from _properties(node.get(key), (*path, "*"))
    for key in ("allOf", "oneOf", "anyOf"):
        for sub in node.get(key) or []:
            yield from _properties(sub, path)
            yield from _properties(sub.get("then"), path)


def test_every_config_key_is_described_in_the_schema(root):
    """Each key a config may hold has a description in the schema (its one reference)."""
    schema = yaml.safe_load((root / "workflow/schemas/config.schema.yaml").read_text())
    described = {}
    for path, node in _properties(schema):
        described.setdefault(path, False)
        described[path] |= bool(isinstance(node, dict) and node.get("description"))
    missing = sorted(p for p, ok in described.items() if not ok)
    assert len(described) > 100 and not missing, missing
