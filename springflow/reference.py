"""The shipped paper-fidelity reference run (``reference/paper-fidelity/``): what it holds,
how it is written from a finished run, and whether the current code would still produce it.

    python -m springflow.reference ship WORKDIR --time TIME_V.txt --prediction PRED.json
    python -m springflow.reference check

``ship`` copies a finished ``snakemake --configfile config.paper.yaml`` run's reproduction
report (md, html, json), every product JSON and PNG and the merged config it ran with, and
writes ``provenance.json``. ``check`` lists what makes the shipped reference stale: claim
ids or the product list that the current code and ``config.paper.yaml`` would not give, or
a different config hash (all computed without running anything). Product JSON key sets are
checked against a real run of the current code by ``tests/test_workflow.py``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shutil
import sys
from pathlib import Path

from .cli import UserError, tool  # noqa: I001 - the one error convention

ROOT = Path(__file__).resolve().parents[1]
REFERENCE_DIR = "reference/paper-fidelity"
RESHIP_PENDING: str | None = None
"""Why the shipped reference may differ from what the code and config give now: while set,
the reference tests report what differs as an expected failure; the re-ship sets it to
None, which makes them strict again."""
PAPER_CONFIG = "config.paper.yaml"
REPORT_FILES = ("reproduction.md", "reproduction.html", "reproduction.json")
PROVENANCE_KEYS = ("commit", "config_hash", "wall_seconds", "cpu_seconds", "machine",
                   "predicted_seconds", "date")
"""The keys provenance.json must carry (the reference issue's contract)."""


def paper_config(root: Path = ROOT) -> dict:
    """config.yaml with config.paper.yaml merged onto it and validated as the Snakefile does
    (the schema's defaults filled in): the config every job of the paper run hashes."""
    from snakemake.utils import validate

    from .config import merged_config

    cfg = merged_config(root / "config.yaml", root / PAPER_CONFIG)
    validate(cfg, str(root / "workflow/schemas/config.schema.yaml"))
    return cfg


def expected(root: Path = ROOT) -> dict:
    """What the current code and config.paper.yaml give without running: the config hash,
    the report's claim ids and the products the config enables."""
    from .config import config_hash
    from .products import enabled_products
    from .report import CLAIMS

    cfg = paper_config(root)
    return {"config_hash": config_hash(cfg), "claim_ids": [c.id for c in CLAIMS],
            "products": enabled_products(cfg)}


def product_keys(doc: dict) -> list[str]:
    """The key set of a product JSON (its public top-level keys), sorted."""
    return sorted(k for k in doc if not k.startswith("_"))


def shipped(ref: Path) -> dict:
    """What the shipped reference holds: its provenance, claim ids and product key sets."""
    ref = Path(ref)
    prov = json.loads((ref / "provenance.json").read_text())
    rep = json.loads((ref / "reproduction.json").read_text())
    products = {p.stem: product_keys(json.loads(p.read_text()))
                for p in sorted((ref / "products").glob("*.json"))}
    return {"provenance": prov, "claim_ids": [c["id"] for c in rep["claims"]],
            "products": products}


def staleness(ref: Path | None = None, root: Path = ROOT,
              current_keys: dict[str, list[str]] | None = None) -> list[str]:
    """Why the shipped reference is stale (empty when it is not).

    Parameters
    ----------
    ref : the reference directory (default ``reference/paper-fidelity`` under ``root``)
    current_keys : {product: key set} from a run of the current code, compared for the
        products both have (None: not compared)
    """
    ref = Path(ref or root / REFERENCE_DIR)
    have, want = shipped(ref), expected(root)
    out = []
    missing = [k for k in PROVENANCE_KEYS if have["provenance"].get(k) is None]
    if missing:
        out.append(f"provenance.json lacks {missing}")
    if have["provenance"].get("config_hash") != want["config_hash"]:
        out.append(f"config hash {have['provenance'].get('config_hash')} shipped, "
                   f"{want['config_hash']} from config.yaml + {PAPER_CONFIG} now")
    if sorted(have["products"]) != sorted(want["products"]):
        out.append(f"products differ: shipped {sorted(have['products'])}, enabled now "
                   f"{sorted(want['products'])}")
    for name, keys in sorted((current_keys or {}).items()):
        if name in have["products"] and keys != have["products"][name]:
            gone = sorted(set(have["products"][name]) - set(keys))
            new = sorted(set(keys) - set(have["products"][name]))
            out.append(f"product {name}: keys {new} new, {gone} gone")
    if out:  # the products themselves are not what the code and config give: a run
        return out + ["rerun the paper config and ship it (docs/benchmarks.md: the "
                      "paper-fidelity reference), or say in the commit why the shipped run "
                      "still stands"]
    if not (ref / "products" / "SHA256SUMS").is_file():
        return [f"{ref}/products/SHA256SUMS: missing (the shipped report cannot be rebuilt "
                "from checked products)"]
    from .report.rebuild import differences

    # the claims are read from the shipped products: a new claim, a changed rule or
    # reading needs the report rebuilt, not a run
    if gone := sorted(set(have["claim_ids"]) - set(want["claim_ids"])):
        out.append(f"claims {gone} shipped but no longer in the report")
    out += differences(ref)
    if out:
        out.append("rebuild the shipped report from its products (no run): python -m "
                   "springflow.report.rebuild reference/paper-fidelity --why '...'")
    return out


def time_v(path: Path) -> dict:
    """Wall, CPU seconds and peak memory from GNU time's ``-v`` report."""
    text = Path(path).read_text()

    def field(name):
        m = re.search(rf"{re.escape(name)}: (.+)", text)
        if not m:
            raise ValueError(f"{path}: no '{name}' line (not a /usr/bin/time -v report)")
        return m.group(1).strip()

    parts = [float(x) for x in field("Elapsed (wall clock) time (h:mm:ss or m:ss)").split(":")]
    wall = sum(p * 60 ** k for k, p in enumerate(reversed(parts)))
    user, sys_ = float(field("User time (seconds)")), float(field("System time (seconds)"))
    return {"wall_seconds": wall, "cpu_seconds": user + sys_, "user_seconds": user,
            "system_seconds": sys_, "max_rss_kb": int(field("Maximum resident set size "
                                                            "(kbytes)")),
            "exit_status": int(field("Exit status"))}


def machine() -> dict:
    """The machine a run was timed on."""
    cpu = None
    try:
        cpu = next((ln.split(":", 1)[1].strip() for ln in
                    Path("/proc/cpuinfo").read_text().splitlines()
                    if ln.startswith("model name")), None)
    except OSError:
        pass
    mem = None
    try:
        mem = int(next(ln.split()[1] for ln in Path("/proc/meminfo").read_text().splitlines()
                       if ln.startswith("MemTotal"))) // 1024
    except (OSError, StopIteration):
        pass
    return {"cpu": cpu or platform.processor(), "cores": os.cpu_count(), "memory_mib": mem,
            "system": platform.platform(), "python": platform.python_version()}


TARGET_SECONDS = 3600.0
"""The paper run's wall-time target on 2 cores (the performance issue's hour)."""


JOB_STATS = re.compile(r"^Job stats:\n.*?\n-+\s+-+\n(.*?)\ntotal\s+(\d+)", re.M | re.S)


def jobs_run(workdir: Path) -> list[dict]:
    """The jobs each Snakemake invocation in ``workdir`` ran, by rule, from the "Job
    stats" table of its log (``.snakemake/log/``, oldest first): what that invocation
    reran; every other job of the DAG it reused from an earlier one."""
    out = []
    for log in sorted((Path(workdir) / ".snakemake" / "log").glob("*.snakemake.log")):
        m = JOB_STATS.search(log.read_text(errors="replace"))
        if not m:
            continue
        rules = dict((r.split()[0], int(r.split()[1])) for r in m.group(1).splitlines()
                     if len(r.split()) == 2)
        out.append({"log": log.name, "jobs": int(m.group(2)), "by_rule": rules})
    return out


def ship(workdir: Path, dest: Path, time_file: Path | list[Path], prediction: Path,
         note: str | None = None) -> dict:
    """Copy a finished paper run's report, product JSONs and PNGs and merged config from
    ``workdir`` into ``dest`` and write ``dest/provenance.json``. Refuses a run whose report
    is missing or whose config hash is not config.paper.yaml's; nothing is written then.

    ``time_file``: the ``/usr/bin/time -v`` report of the run, or one per invocation when
    the run was completed by a later one (their wall and CPU times add up; each is kept
    in ``invocations`` with its exit status). Only the last must have exited with 0: an
    earlier one may have been interrupted, and Snakemake's next invocation resumes it."""
    from .io import write_json

    workdir, dest = Path(workdir), Path(dest)
    res = workdir / "results"
    rep, want = _paper_report(res / "report" / "reproduction.json")
    prov = rep.get("provenance") or {}
    parts, timing, ran = _timing(time_file, workdir)
    pred = _portable(json.loads(Path(prediction).read_text()))
    figures = sorted((res / "figures").glob("*.json"))
    commits = sorted({(json.loads(f.read_text()).get("provenance") or {}).get("commit")
                      for f in figures} - {None})
    run_commits = sorted({r.get("provenance", {}).get("commit")
                          for r in _run_records(res)} - {None})
    kernels = mesh_linear_algebra(res)
    tmp = dest.with_name(f".{dest.name}.tmp")  # built aside, moved in place when complete
    _copy_run(res, tmp, figures, want)
    # the commit the runs were made at (the report may have been remade later)
    commit = run_commits[0] if len(run_commits) == 1 else prov.get("commit")
    out = {"commit": commit, "report_commit": prov.get("commit"), "dirty": prov.get("dirty"),
           "config_hash": want,
           "config_files": ["config.yaml", PAPER_CONFIG],
           "command": f"/usr/bin/time -v snakemake --cores 2 --configfile {PAPER_CONFIG}",
           "wall_seconds": timing["wall_seconds"], "cpu_seconds": timing["cpu_seconds"],
           "max_rss_kb": timing["max_rss_kb"], "machine": machine(),
           "mesh_linear_algebra": kernels,
           "invocations": [{k: t[k] for k in ("wall_seconds", "cpu_seconds", "max_rss_kb",
                                              "exit_status")} for t in parts],
           "target_seconds": TARGET_SECONDS,
           "target_met": bool(timing["wall_seconds"] <= TARGET_SECONDS),
           "predicted_seconds": pred["total_seconds_2cores"], "prediction": pred,
           "date": prov.get("date"), "lammps_version": prov.get("lammps_version"),
           "product_commits": commits, "run_commits": run_commits,
           "replicas": rep.get("replicas"), "counts": rep.get("counts"), "note": note,
           # what each invocation reran (the rest of its DAG it reused)
           "jobs_run": ran}
    out.update(lineage(dest, rep))
    write_json(tmp / "provenance.json", out)
    from .report.rebuild import write as rebuild_report
    from .report.rebuild import write_sums

    write_sums(tmp / "products")  # what the shipped report is rebuilt from, and checked by
    rebuild_report(tmp)  # links into products/, commands with --configfile
    if dest.exists():
        shutil.rmtree(dest)
    tmp.rename(dest)
    return out


def _paper_report(rep_json: Path) -> tuple[dict, str]:
    """The run's reproduction report and config.paper.yaml's hash; FileNotFoundError or
    ValueError when the report is missing or was made from another config."""
    if not rep_json.is_file():
        raise FileNotFoundError(f"{rep_json}: the run has no reproduction report")
    rep = json.loads(rep_json.read_text())
    prov = rep.get("provenance") or {}
    want = expected(ROOT)["config_hash"]
    if prov.get("config_hash") != want:
        raise ValueError(f"{rep_json}: config hash {prov.get('config_hash')} is not "
                         f"{PAPER_CONFIG}'s {want}")
    return rep, want


def _timing(time_file, workdir: Path) -> tuple[list[dict], dict, list]:
    """Each invocation's ``time -v`` report, their sum (wall, CPU, peak memory) and the
    jobs each invocation ran; ValueError unless the last exited with 0 and there is one
    report per invocation that ran jobs."""
    files = list(time_file) if isinstance(time_file, list | tuple) else [time_file]
    parts = [time_v(f) for f in files]
    if parts[-1]["exit_status"] != 0:  # earlier invocations may have been interrupted
        raise ValueError(f"{files[-1]}: the run's last invocation exited with "
                         f"{parts[-1]['exit_status']}")
    ran = jobs_run(workdir)
    if ran and len(ran) != len(parts):  # each time file is shown beside its log's jobs
        raise ValueError(f"{len(parts)} --time file(s) for the {len(ran)} invocation(s) "
                         f"that ran jobs in {workdir}/.snakemake/log: give one per "
                         "invocation, in the order they ran")
    timing = {"wall_seconds": sum(t["wall_seconds"] for t in parts),
              "cpu_seconds": sum(t["cpu_seconds"] for t in parts),
              "max_rss_kb": max(t["max_rss_kb"] for t in parts)}
    return parts, timing, ran


def _copy_run(res: Path, tmp: Path, figures: list[Path], config_hash: str) -> None:
    """Copy the report, the checked product JSONs with their PNGs and captions, and the
    merged config from the run's ``res`` into a fresh ``tmp``."""
    from .integrity import checked

    if tmp.exists():
        shutil.rmtree(tmp)
    (tmp / "products").mkdir(parents=True)
    for name in REPORT_FILES:
        shutil.copyfile(res / "report" / name, tmp / name)
    for f in figures:
        checked(f)  # the product is the one its job wrote (its manifest vouches for it)
        shutil.copyfile(f, tmp / "products" / f.name)
        for extra in (f.with_suffix(".png"), f.with_suffix(".caption.md")):
            if extra.is_file():
                shutil.copyfile(extra, tmp / "products" / extra.name)
    shutil.copyfile(res / "configs" / f"{config_hash}.yaml", tmp / "config.yaml")


def lineage(dest: Path, rep: dict) -> dict:
    """What a reference shipped to ``dest`` records of the one it replaces there: the
    ``previous`` reference's commit and counts, the verdicts that changed from it and why
    (``changes_from_previous``), and the ``history`` of the references before, newest first,
    each with the ``rebuilds`` of its report it had ({} where nothing was shipped yet)."""
    from .report.changes import verdict_changes

    out = {}
    prov_file, rep_file = dest / "provenance.json", dest / "reproduction.json"
    before = json.loads(prov_file.read_text()) if prov_file.is_file() else None
    if rep_file.is_file():
        prev = json.loads(rep_file.read_text())
        out["previous"] = {"commit": (before or {}).get("commit"),
                           "counts": prev.get("counts")}
        out["changes_from_previous"] = verdict_changes(prev, rep)
    if before is not None:
        kept = {k: before.get(k) for k in ("commit", "date", "counts",
                                           "changes_from_previous")}
        if before.get("rebuilds"):
            kept["rebuilds"] = before["rebuilds"]
        out["history"] = [kept, *(before.get("history") or [])]
    return out


def _portable(obj):
    """A record with every absolute path replaced by its last component (a shipped file
    names no machine path; the prediction names its calibration run and config files)."""
    if isinstance(obj, dict):
        return {k: _portable(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_portable(v) for v in obj]
    if isinstance(obj, str) and obj.startswith("/") and " " not in obj:
        return Path(obj).name
    return obj


def mesh_linear_algebra(res: Path) -> list[dict] | None:
    """The BLAS kernels the run's networks were built on, read from its mesh records
    (``results/meshes/*/topology.json``, each after its manifest has vouched for it): each
    distinct library entry once, with the networks built on it; None when no record names
    them (a run before they were kept). Amorphous networks are the same to the bit only on
    the same kernels (RESULTS.md section aa). A record its manifest refuses raises
    :class:`springflow.io.CorruptFile`."""
    from .integrity import read_json

    seen: dict[str, dict] = {}
    for p in sorted(res.glob("meshes/*/topology.json")):
        for lib in read_json(p).get("linear_algebra") or []:
            entry = seen.setdefault(json.dumps(lib, sort_keys=True), {**lib, "networks": []})
            entry["networks"].append(p.parent.name)
    return list(seen.values()) or None


def _run_records(res: Path):
    for p in res.glob("*/*/*/run.json"):
        try:
            yield json.loads(p.read_text())
        except (OSError, ValueError):
            continue


@tool("springflow.reference")
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="springflow.reference", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("ship", help="copy a finished paper run into reference/paper-fidelity")
    s.add_argument("workdir", type=Path)
    s.add_argument("--time", type=Path, required=True, action="append",
                   help="/usr/bin/time -v report (again for each later invocation)")
    s.add_argument("--prediction", type=Path, required=True,
                   help="benchmarks/predict_cost.py --json output for config.paper.yaml")
    s.add_argument("--dest", type=Path, default=ROOT / REFERENCE_DIR)
    s.add_argument("--note", default=None)
    sub.add_parser("check", help="say whether the shipped reference is stale")
    args = ap.parse_args(argv)
    if args.cmd == "ship":
        for f, what in ((args.workdir, "working folder of the paper run"),
                        *((t, "/usr/bin/time -v report") for t in args.time),
                        (args.prediction, "predict_cost --json file")):
            if not (f.is_dir() if f is args.workdir else f.is_file()):
                raise UserError(f"{f}: no such {what}")
        out = ship(args.workdir, args.dest, args.time, args.prediction, args.note)
        print(f"shipped {args.dest}: {out['wall_seconds']:.0f} s wall, "
              f"{out['cpu_seconds']:.0f} CPU-s, predicted {out['predicted_seconds']:.0f} s")
        return 0
    problems = staleness()
    print("\n".join(problems) if problems else "the shipped reference is current")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
