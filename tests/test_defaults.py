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
