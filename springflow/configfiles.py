"""Reading the workflow's config files safely, and config errors as one line.

Snakemake reads the config files itself; before anything walks their values (the schema
check, the config check), :func:`check_config_files` refuses what would hang or mislead
(alias bombs, recursive aliases, repeated keys) and :func:`check_schema` reports the first
schema violation as one line that leads with the key path, with the nearest allowed key for
a misspelt one and the YAML 1.1 hint for numbers read as strings. :func:`guard` turns a
user error into that one line and exit status 1 (no traceback) when run by Snakemake.
"""

from __future__ import annotations

import sys
from pathlib import Path

MAX_CONFIG_NODES = 100_000
"""Largest number of values a config file may expand to (its aliases expanded): a config is
a few hundred values; an alias bomb is millions."""


def _expanded_size(node, memo: dict) -> int:
    """Number of YAML nodes ``node`` stands for with every alias expanded (memoized on the
    node objects aliases share, so this is linear in the file, not in the expansion)."""
    import yaml

    key = id(node)
    if key in memo:
        if memo[key] is None:
            raise ValueError("a recursive alias (an anchor used inside itself)")
        return memo[key]
    memo[key] = None
    if isinstance(node, yaml.MappingNode):
        n = 1 + sum(_expanded_size(k, memo) + _expanded_size(v, memo) for k, v in node.value)
    elif isinstance(node, yaml.SequenceNode):
        n = 1 + sum(_expanded_size(v, memo) for v in node.value)
    else:
        n = 1
    memo[key] = n
    return n


def check_config_files(paths) -> None:
    """Refuse, before anything reads their values, config files that are not plain YAML
    mappings of reasonable size: an alias bomb (anchors whose expansion exceeds
    :data:`MAX_CONFIG_NODES` values; the schema check would walk every one), a recursive
    alias, a repeated key in one mapping (YAML loaders silently keep the last one, so a
    duplicated network or scene would vanish). Merge keys (``<<: *anchor``) are taken as
    YAML defines them. Raises ValueError naming the file and line."""
    import yaml

    class Loader(yaml.SafeLoader):
        pass

    def construct(loader, node, deep=False):
        loader.flatten_mapping(node)  # merge keys, as SafeLoader itself does
        seen = set()
        for key_node, _ in node.value:
            key = loader.construct_object(key_node, deep=deep)
            if key in seen:
                raise ValueError(f"{node.start_mark.name}: duplicate key {key!r} at line "
                                 f"{key_node.start_mark.line + 1}")
            seen.add(key)
        return yaml.SafeLoader.construct_mapping(loader, node, deep=deep)

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, construct)
    for p in paths:
        try:
            text = Path(p).read_text()
        except OSError as exc:
            raise ValueError(f"config file {p}: {exc.strerror}") from None
        try:
            node = yaml.compose(text, Loader=yaml.SafeLoader)
        except yaml.YAMLError as exc:
            raise ValueError(f"config file {p}: not valid YAML ({_one_line(exc)})") from None
        try:
            size = 0 if node is None else _expanded_size(node, {})
        except ValueError as exc:
            raise ValueError(f"config file {p}: {exc}") from None
        if size > MAX_CONFIG_NODES:
            raise ValueError(f"config file {p}: it holds {size:.3g} values, aliases expanded "
                             f"(at most {MAX_CONFIG_NODES} are accepted: a springflow config "
                             "is a few hundred; a sweep this large would plan for hours, and "
                             "aliases that expand this far are an alias bomb); split the "
                             "sweep into several runs")
        try:
            yaml.load(text, Loader=Loader)  # noqa: S506 - SafeLoader subclass
        except yaml.YAMLError as exc:
            raise ValueError(f"config file {p}: not valid YAML ({_one_line(exc)})") from None
        except ValueError as exc:
            raise ValueError(str(exc).replace("<unicode string>", str(p))) from None


def load_config_file(path: str | Path) -> dict:
    """One config file, read as the workflow reads it: refused by :func:`check_config_files`
    (repeated keys, alias bombs, not YAML) before it is parsed; a missing file is named."""
    import yaml

    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(2, "no such config file", str(p))
    check_config_files([p])
    data = yaml.safe_load(p.read_text()) or {}
    if not isinstance(data, dict):
        raise ValueError(f"config file {p}: not a mapping of keys to values")
    return data


def _one_line(exc) -> str:
    return " ".join(str(exc).split())


def _path(error) -> str:
    parts = []
    for p in error.absolute_path:
        parts.append(f"[{p}]" if isinstance(p, int) else (f".{p}" if parts else str(p)))
    return "".join(parts) or "(top level)"


def _nearest(word: str, choices) -> str:
    import difflib

    close = difflib.get_close_matches(str(word), [str(c) for c in choices], n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def schema_message(error) -> str:
    """One line for a jsonschema ValidationError: the key path first, what is wrong, and a
    hint where one helps (the nearest allowed key, numbers YAML 1.1 reads as strings)."""
    where = _path(error)
    if error.validator == "additionalProperties":
        allowed = list(error.schema.get("properties") or {})
        extra = sorted(set(error.instance) - set(allowed)) if isinstance(error.instance,
                                                                          dict) else []
        if extra:
            key = extra[0]
            at = f"{where}.{key}" if where != "(top level)" else key
            return (f"{at}: unknown key{_nearest(key, allowed)} (allowed here: "
                    f"{', '.join(allowed)})")
    msg = error.message
    if len(msg) > 200:
        msg = msg[:200] + "..."
    hint = ""
    if error.validator == "type" and isinstance(error.instance, str):
        try:
            float(error.instance)
            hint = (f" (YAML 1.1 reads {error.instance!r} as a string: write the mantissa "
                    f"with a decimal point and the exponent with a sign, e.g. 1.0e-3)")
        except ValueError:
            pass
    return f"{where} = {error.instance!r}: {msg}{hint}" if not isinstance(
        error.instance, (dict, list)) else f"{where}: {msg}{hint}"


def check_schema(config: dict, schema_path: str | Path) -> None:
    """Refuse a config the schema refuses, as one line (:func:`schema_message`) naming the
    most relevant violation (jsonschema's ``best_match``). Fills no defaults: Snakemake's
    ``validate`` does that after this has passed."""
    import jsonschema
    import yaml

    schema = yaml.safe_load(Path(schema_path).read_text())
    base = jsonschema.validators.validator_for(schema)
    # an integer is written as one: JSON Schema counts 1.0 as an integer, but LAMMPS ranks,
    # replicas and seeds given as 1.0 would fail in the job, not here
    strict = base.TYPE_CHECKER.redefine(
        "integer", lambda checker, x: isinstance(x, int) and not isinstance(x, bool))
    cls = jsonschema.validators.extend(base, type_checker=strict)
    error = jsonschema.exceptions.best_match(cls(schema).iter_errors(config))
    if error is not None:
        raise ValueError(schema_message(error))


def guard(check, *args, **kwargs):
    """Run a config check; a user error (ValueError, OSError) ends the process with its one
    line on stderr and exit status 1, so Snakemake prints no traceback."""
    try:
        return check(*args, **kwargs)
    except (ValueError, OSError) as exc:
        print(f"springflow config error: {exc}", file=sys.stderr)
        sys.exit(1)
