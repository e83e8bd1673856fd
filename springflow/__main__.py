"""The ``springflow`` command: ``springflow run``, ``verify``, ``compare``, ``runs``,
``export``, ``page``, ``ship``, ``seedcheck``, ``predict`` (each ``--help``).
``python -m springflow.X`` keeps working; both follow one error convention
(:mod:`springflow.cli`)."""

from __future__ import annotations

import importlib
import os
import shutil
import sys
from pathlib import Path

from .cli import UserError, tool

COMMANDS = {
    "run": (None, "check the config files, then run the workflow (Snakemake's own options "
                  "are passed on: springflow run --cores 2 --configfile config.paper.yaml)"),
    "verify": ("springflow.verify", "check every file of a results tree against its manifest"),
    "compare": ("springflow.compare", "compare the products of two result trees bitwise"),
    "runs": ("springflow.runtable", "the table of every NVE run of a results tree"),
    "export": ("springflow.export", "a run's trajectory as extended XYZ"),
    "page": ("springflow.results_page", "the results page of a results tree"),
    "ship": ("springflow.reference", "ship a finished paper run as the reference"),
    "seedcheck": ("springflow.seedcheck", "which verdicts flip between two seeds' runs"),
    "predict": (None, "the predicted cost of a config (benchmarks/predict_cost.py: springflow "
                      "predict config.paper.yaml --calibrate=results)"),
}

VALUE_OPTIONS = ("--configfile", "--configfiles", "--directory", "-d", "--snakefile", "-s")


def _values(argv: list[str], names: tuple[str, ...]) -> list[str]:
    """The values given to the options ``names`` (``--opt v1 v2``, ``--opt=v``)."""
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if "=" in a and a.split("=", 1)[0] in names:
            out.append(a.split("=", 1)[1])
        elif a in names:
            i += 1
            while i < len(argv) and not argv[i].startswith("-"):
                out.append(argv[i])
                i += 1
            continue
        i += 1
    return out


def run(argv: list[str]) -> int:
    """Check the config files Snakemake will read (each exists and is plain YAML without
    repeated keys), then replace this process by Snakemake with ``argv``."""
    from .configfiles import check_config_files

    if argv[:1] in (["-h"], ["--help"]):
        print("usage: springflow run [SNAKEMAKE OPTIONS]\n\n" + COMMANDS["run"][1])
        return 0
    workdir = Path((_values(argv, ("--directory", "-d")) or ["."])[-1])
    if not workdir.is_dir():
        raise UserError(f"--directory {workdir}: no such folder")
    files = [Path(f) for f in _values(argv, ("--configfile", "--configfiles"))]
    snakefile = _values(argv, ("--snakefile", "-s"))
    if not snakefile and not Path("Snakefile").is_file():
        here = Path(__file__).resolve().parents[1] / "Snakefile"
        if not here.is_file():
            raise UserError("no Snakefile here: run from the project folder, or give "
                            "--snakefile")
        argv = ["--snakefile", str(here), *argv]
    base = workdir / "config.yaml"
    for f in [*([base] if base.is_file() else []), *files]:
        if not f.is_file():
            raise UserError(f"--configfile {f}: no such config file")
    check_config_files([base, *files] if base.is_file() else files)
    exe = shutil.which("snakemake", path=str(Path(sys.executable).parent)) or \
        shutil.which("snakemake")
    if exe is None:
        raise UserError("snakemake is not installed: python -m pip install -e .")
    sys.stdout.flush()
    os.execv(exe, [exe, *argv])
    return 0  # not reached


def predict(argv: list[str]) -> int:
    """Run the project's cost predictor (``benchmarks/predict_cost.py``) with ``argv``."""
    import runpy

    script = Path(__file__).resolve().parents[1] / "benchmarks" / "predict_cost.py"
    if not script.is_file():
        raise UserError(f"{script}: not here (springflow predict needs the project folder: "
                        "install it with pip install -e .)")
    sys.argv = [str(script), *argv]
    try:
        runpy.run_path(str(script), run_name="__main__")
    except SystemExit as exc:
        return int(exc.code or 0) if not isinstance(exc.code, str) else 2
    return 0


def usage() -> str:
    width = max(map(len, COMMANDS))
    lines = ["usage: springflow COMMAND [OPTIONS]  (springflow COMMAND --help)", "",
             "commands:"]
    lines += [f"  {name:{width}}  {text}" for name, (_, text) in COMMANDS.items()]
    return "\n".join(lines)


@tool("springflow")
def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(usage())
        return 0 if argv else 2
    cmd, rest = argv[0], argv[1:]
    if cmd not in COMMANDS:
        raise UserError(f"unknown command {cmd!r}: one of {', '.join(COMMANDS)}")
    if cmd == "run":
        return run(rest)
    if cmd == "predict":
        return predict(rest)
    module = importlib.import_module(COMMANDS[cmd][0])
    return module.main(rest)


if __name__ == "__main__":
    sys.exit(main())
