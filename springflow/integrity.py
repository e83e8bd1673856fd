"""One integrity rule for every file a stage writes and a stage or product reads.

The writer of a job's outputs records, after them, a manifest beside its record
(``run.json`` -> ``run.json.sha256``, JSON): the SHA-256 and size of every file the job wrote
(paths relative to the manifest, so a tree can be moved or checked from anywhere) and the
job's identity: its stage, its wildcards (network, scene, case, ...) and the hash of its own
parameters (:func:`stage_params`, the same function the rule's parameters come from). A
record's own checksum cannot live inside it; the manifest holds it.

Every reader goes through :func:`checked`: it finds the manifest that lists the file, and
refuses (:class:`springflow.io.CorruptFile`, naming the file and the mismatch) a file whose
bytes differ, a file no manifest lists, and, given the config, a manifest whose identity is
not the one the file's path and the config call for (a record copied from another network
or case, or written with other parameters). A file without a manifest is refused, never
trusted.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import json
import os
import re
from pathlib import Path

from .io import CorruptFile, atomic_path, sha256
from .layout import MANIFEST_SUFFIX as SUFFIX  # JSON inside, not *.json: no glob

FORMAT = 1


def manifest_of(record: str | os.PathLike) -> Path:
    """The manifest of a job whose record is ``record`` (``run.json`` -> ``run.json.sha256``)."""
    p = Path(record)
    return p.with_name(p.name + SUFFIX)


def params_hash(params) -> str:
    """SHA-256 (16 hex digits) of a job's parameters, key order independent (also the
    config hash: :func:`springflow.config.config_hash`)."""
    blob = json.dumps(params, sort_keys=True, default=str).encode()
    return hashlib.sha256(blob).hexdigest()[:16]


def job_inputs(paths) -> dict[str, str]:
    """Record the manifests of a job's declared inputs (``snakemake.input``): each file's
    manifest and that manifest's SHA-256. A manifest holds its files' digests and its own
    inputs' digests, so its digest is the identity of everything upstream of it (as Nix,
    Bazel and DVC key a build by its inputs' hashes); a job's manifest keeps these, and a
    reader refuses a file whose job was made from inputs that are not the tree's now
    (:func:`input_problems`). Inputs no manifest lists are left out (the job's reads
    refuse them)."""
    out = {}
    for p in paths:
        try:
            m = find_manifest(p)[0]
        except CorruptFile:
            continue
        out[str(m.resolve())] = manifest_digest(m)
    return out


def write_manifest(record: str | os.PathLike, files=(), identity: dict | None = None,
                   known: dict | None = None, inputs: dict | None = None) -> Path:
    """Record the SHA-256 of ``record`` and of every path in ``files`` (the job's other
    outputs; directories: every file under them) with the job's ``identity``. Written last,
    atomically: a job interrupted before it has no manifest, so its outputs are refused.
    ``known``: {path: sha256} the job computed already (large dumps are hashed once);
    ``inputs``: {input manifest: its SHA-256} (:func:`job_inputs`). The workflow's jobs
    call it through :func:`job` alone."""
    record = Path(record)
    known = {Path(k).resolve(): v for k, v in (known or {}).items()}
    base = manifest_of(record).parent
    paths: list[Path] = [record]
    for f in files:
        f = Path(f)
        paths += sorted(p for p in f.rglob("*") if p.is_file()) if f.is_dir() else [f]
    entries = {}
    for p in dict.fromkeys(paths):
        rel = os.path.relpath(p, base)
        digest = known.get(p.resolve()) or sha256(p)
        entries[rel] = {"sha256": digest, "bytes": p.stat().st_size}
    data = {"format": FORMAT, "record": os.path.relpath(record, base),
            "identity": identity or {}, "files": entries}
    out = manifest_of(record)
    inputs = {os.path.relpath(k, base.resolve()): v for k, v in sorted((inputs or {}).items())
              if Path(k) != out.resolve()}
    if inputs:
        data["inputs"] = inputs
    with atomic_path(out) as tmp:
        tmp.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    return out


@contextlib.contextmanager
def job(spec):
    """Run a job (:class:`springflow.stages.job.Job`): record the manifests of its declared
    inputs (:func:`job_inputs`), then, once the body has returned, write the manifest of
    its declared outputs with its identity; a body that raises leaves no manifest, so its
    outputs are refused. The one writer of manifests."""
    inputs = job_inputs(spec.inputs())
    yield spec
    write_manifest(spec.record, spec.outputs(), spec.identity, known=spec.known,
                   inputs=inputs)


def read_manifest(path: str | os.PathLike) -> dict:
    """A manifest, parsed once per version of the file (a product reads many files that
    one manifest lists)."""
    p = Path(path)
    try:
        st = p.stat()
    except OSError as exc:
        raise CorruptFile(f"{p}: not a readable manifest ({exc})") from None
    return _parsed(str(p.resolve()), st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=256)
def _parsed(path: str, mtime_ns: int, size: int) -> dict:
    p = Path(path)
    try:
        data = json.loads(p.read_text())
    except (OSError, ValueError) as exc:
        raise CorruptFile(f"{p}: not a readable manifest ({exc})") from None
    if not isinstance(data, dict) or not isinstance(data.get("files"), dict):
        raise CorruptFile(f"{p}: not a springflow manifest")
    return data


def find_manifest(path: str | os.PathLike) -> tuple[Path, dict, str]:
    """(manifest path, manifest, the file's entry name) of the manifest that lists ``path``:
    looked for in the file's directory and the two above it."""
    p = Path(path)
    if not p.exists():
        raise CorruptFile(f"{p}: no such file (check the path; the workflow makes it, with "
                          "its manifest, when a rule asks for it)")
    d = p.parent
    for _ in range(3):
        for m in sorted(d.glob("*" + SUFFIX)):
            data = read_manifest(m)
            rel = os.path.relpath(p, d)
            if rel in data["files"]:
                return m, data, rel
        if d.parent == d:
            break
        d = d.parent
    raise CorruptFile(f"{p}: no manifest lists it (written by an older springflow, by hand, "
                      "or its job did not finish): delete it and rerun the workflow, which "
                      "makes it again with its manifest")


def check_bytes(path: str | os.PathLike, manifest: Path, entry: dict) -> None:
    p = Path(path)
    if not p.is_file():
        raise CorruptFile(f"{p}: missing (listed in {manifest})")
    if p.stat().st_size != entry["bytes"] or sha256(p) != entry["sha256"]:
        raise CorruptFile(f"{p} was changed after it was written (its sha256 differs from "
                          f"the one in {manifest}): delete it and rerun the workflow")


def input_problems(manifest: Path, data: dict, root: Path | None = None) -> list[str]:
    """What differs between the inputs a job was made from (its manifest's ``inputs``:
    {input manifest, relative path: its SHA-256 then}) and the tree now: an input manifest
    missing, changed (the input was remade, or this job's files were copied from a tree
    made with another config, relaxation or input) or, with ``root``, outside the tree."""
    inputs = data.get("inputs") or {}
    if not isinstance(inputs, dict):
        return [f"{manifest}: its inputs are malformed: not a manifest springflow wrote"]
    m = Path(manifest)
    redo = f"delete {m.parent / Path(m.name).stem} and rerun the workflow"
    out = []
    for rel, digest in sorted(inputs.items()):
        p = Path(os.path.normpath(m.parent / str(rel)))
        if root is not None and not inside(p, root):
            out.append(f"{m}: its input {rel!r} points outside the tree {root}: refused")
        elif not p.is_file():
            out.append(f"{m}: its job was made from {p}, which is missing: {redo}")
        elif manifest_digest(p) != digest:
            out.append(f"{m}: its job was made from {p} as it was then, and that input has "
                       "changed since (remade, or these files were copied from a tree made "
                       f"with another config, relaxation or input): {redo}")
    return out


def inside(path: str | os.PathLike, root: str | os.PathLike) -> bool:
    """``path`` (symbolic links and ``..`` resolved) lies in ``root``."""
    r = Path(path).resolve()
    return Path(root).resolve() in (r, *r.parents)


def manifest_digest(path: str | os.PathLike) -> str:
    """The SHA-256 of a manifest, computed once per version of the file (a product's runs
    share their input manifests)."""
    st = Path(path).stat()
    return _digest(str(Path(path).resolve()), st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=1024)
def _digest(path: str, mtime_ns: int, size: int) -> str:
    return sha256(path)


def checked(path: str | os.PathLike, config: dict | None = None) -> Path:
    """``path``, after its manifest has vouched for it: its bytes are those its job wrote
    and, with ``config``, the job is the one the path and the config call for
    (:func:`expected_identity`). Raises :class:`springflow.io.CorruptFile` otherwise."""
    m, data, rel = find_manifest(path)
    check_bytes(path, m, data["files"][rel])
    record = m.parent / data["record"]
    found = stage_of(record)
    if found is not None:  # a file of the workflow's layout: its job must be the path's
        stage, w = found
        want = expected_identity(record, config) if config else {"stage": stage, **w}
        have = data.get("identity") or {}
        bad = [f"{k} {have.get(k)!r}, expected {v!r}" for k, v in want.items()
               if have.get(k) != v]
        if bad:
            raise CorruptFile(f"{path}: its manifest {m} is of another job ("
                              f"{'; '.join(bad)}): the file was copied from elsewhere or "
                              "made with other parameters; delete it and rerun")
    if problems := input_problems(m, data):
        raise CorruptFile(problems[0])
    return Path(path)


def read_json(path: str | os.PathLike, config: dict | None = None):
    """A JSON record after :func:`checked`, naming the file if it does not parse."""
    p = checked(path, config)
    try:
        return json.loads(p.read_text())
    except ValueError as exc:
        raise CorruptFile(f"{p}: not a valid JSON record ({exc})") from None


# --- which job wrote a path, and with which parameters -----------------------------------

def path_pattern(template: str) -> re.Pattern:
    """A regex of a :mod:`springflow.layout` path whose ``{wildcards}`` are named groups
    (none spans a '/'), matching the path anywhere below a folder."""
    parts = re.split(r"(\{\w+\})", template)
    rx = "".join(f"(?P<{p[1:-1]}>[^/]+)" if p.startswith("{") else re.escape(p)
                 for p in parts)
    return re.compile(rf"(?:^|.*/){rx}$")


@functools.lru_cache(maxsize=1)
def _records() -> list[tuple[str, re.Pattern]]:
    from .pipeline import STAGES

    return [(name, path_pattern(stage.record_pattern)) for name, stage in STAGES.items()]


def stage_of(record: str | os.PathLike) -> tuple[str, dict] | None:
    """(stage, wildcards) of a job record by its path (:mod:`springflow.layout`), or None."""
    s = Path(record).as_posix()
    for stage, rx in _records():
        if m := rx.match(s):
            return stage, m.groupdict()
    return None


def stage_params(stage: str, config: dict, **w) -> dict:
    """The parameters a job of ``stage`` with wildcards ``w`` computes its outputs from
    (:func:`springflow.pipeline.stage_params`)."""
    from .pipeline import stage_params

    return stage_params(stage, config, **w)


def identity_of(stage: str, params: dict | None, **w) -> dict:
    """The identity a job records in its manifest: stage, wildcards and the hash of its
    parameters (a stage without parameters, the report, is its name alone)."""
    from .pipeline import STAGES

    out = {"stage": stage, **{k: str(v) for k, v in w.items()}}
    if STAGES[stage].hashed:
        out["params"] = params_hash(params)
    return out


def identity(stage: str, config: dict, **w) -> dict:
    """The identity of the job of ``stage`` with wildcards ``w`` under ``config``."""
    return identity_of(stage, stage_params(stage, config, **w), **w)


def expected_identity(record: str | os.PathLike, config: dict) -> dict | None:
    """The identity the job behind ``record`` must have under ``config`` (None for a path
    outside the workflow's layout, e.g. an API user's own run)."""
    found = stage_of(record)
    if found is None:
        return None
    stage, w = found
    try:
        return identity(stage, config, **w)
    except (KeyError, StopIteration, ValueError):
        return {"stage": stage, **w}  # the config no longer has this job: wildcards only
