"""Where the workflow keeps its files: one definition of every path, used by the rules
(``workflow/rules/*.smk``) and by the products' declarations of their inputs.

Networks appear in paths under their canonical names (:mod:`springflow.networks`), so one
network is built, relaxed and run once whatever it is called in the config.
"""

from __future__ import annotations

from . import networks
from .scenes import scene_cases

MANIFEST_SUFFIX = ".sha256"
"""A job's manifest is its record's name with this suffix (:mod:`springflow.integrity`)."""

MESH = "results/meshes/{network}"
RELAXED = "results/relaxed/{network}"
SEARCH = "results/search/{network}/search.json"
METHOD = "results/stress_free_methods/{method}/n{size}.json"
RELAX_PATH = "results/relax_paths/{network}/{path}.json"


def path_label(path: dict) -> str:
    """The file label of a relaxation path, one per distinct path: ``sd_dl1e-07``
    (``sd_dl1e-07_force`` when it stops on the net force, ``..._it3`` with ``maxiter: 3``).
    dl_c is written as the shortest text that reads back as the same float, so two paths
    whose dl_c differ in any digit have different labels; ``stop: spring_deformation`` is
    the default and labelled as its absence (it is the same path)."""
    force = "_force" if path.get("stop") == "net_force" else ""
    its = f"_it{int(path['maxiter'])}" if path.get("maxiter") is not None else ""
    return f"{path['minimizer']}_dl{float(path['dl_c'])!r}{force}{its}"


PLAN = "results/plan/{network}/omega_max.json"
MODES = "results/modes/{network}/modes.json"
RUN = "results/{scene}/{network}/{case}/run.json"
WORK_PRECISION_ROWS = "results/work_precision/{network}/rows.json"
STABILITY_ROWS = "results/stability/rows.json"
FIGURE = "results/figures/{product}.{ext}"
REPORT = "results/report/reproduction.{ext}"
CONFIGS = "results/configs/{config_hash}.yaml"
FIGURE_EXTS = ("png", "pdf", "json", "caption.md")

# LAMMPS working directories of the jobs (inputs, logs, dumps: never committed)
RELAX_WORKDIR = RELAXED + "/lammps"
SEARCH_WORKDIR = "results/search/{network}/lammps"
METHOD_WORKDIR = "results/stress_free_methods/{method}/n{size}.lammps"
RELAX_PATH_WORKDIR = "results/relax_paths/{network}/{path}.lammps"
NVE_WORKDIR = "results/{scene}/{network}/{case}/lammps"
WORK_PRECISION_WORKDIR = "results/work_precision/{network}/lammps"
STABILITY_WORKDIR = "results/stability/lammps"

BENCHMARKS = {
    "minimize": "results/benchmarks/minimize/{network}.tsv",
    "stress_free_search": "results/benchmarks/stress_free_search/{network}.tsv",
    "stress_free_method": "results/benchmarks/stress_free_method/{method}_n{size}.tsv",
    "relax_path": "results/benchmarks/relax_path/{network}/{path}.tsv",
    "nve": "results/benchmarks/nve/{scene}/{network}/{case}.tsv",
    "work_precision": "results/benchmarks/work_precision/{network}.tsv",
    "stability": "results/benchmarks/stability.tsv",
    "build_mesh": "results/benchmarks/build_mesh/{network}.tsv",
    "plan": "results/benchmarks/plan/{network}.tsv",
    "modes": "results/benchmarks/modes/{network}.tsv",
    "product": "results/benchmarks/products/{product}.tsv",
    "reproduction_report": "results/benchmarks/reproduction_report.tsv",
}
"""Snakemake's ``benchmark:`` file of every rule (benchmarks/predict_cost.py and
workflow_share.py read them)."""


def mesh_files(names: list[str], file: str) -> list[str]:
    """``results/meshes/<net>/<file>`` of each canonical name."""
    return [f"{MESH.format(network=n)}/{file}" for n in names]


def relaxed_files(names: list[str], file: str) -> list[str]:
    """``results/relaxed/<net>/<file>`` of each canonical name."""
    return [f"{RELAXED.format(network=n)}/{file}" for n in names]


def modes_files(names: list[str]) -> list[str]:
    return [MODES.format(network=n) for n in dict.fromkeys(names)]


def scene_networks(config: dict, *scenes: str) -> list[str]:
    """Canonical names of the networks of ``scenes``, in order, each once."""
    return networks.canonical_list([n for s in scenes for n in config["scenes"][s]["networks"]],
                                   config)


def scene_runs(config: dict, scene: str) -> list[str]:
    """run.json of every (network, case) of a scene."""
    sc = config["scenes"][scene]
    return [RUN.format(scene=scene, network=net, case=case)
            for net in scene_networks(config, scene) for case in scene_cases(sc)]


def runs_of(config: dict, scenes: list[str]) -> list[str]:
    return [r for s in scenes for r in scene_runs(config, s)]


def figure_files(product: str) -> list[str]:
    return [FIGURE.format(product=product, ext=e) for e in FIGURE_EXTS]


def reserved_folders() -> set[str]:
    """The folders of ``results/`` that are not a scene's: a scene of one of these names
    would put its runs among another stage's files (or where verify does not look)."""
    import re

    values = [v for v in globals().values() if isinstance(v, str)]
    values += [v for v in BENCHMARKS.values()]
    return {m for v in values for m in re.findall(r"^results/([A-Za-z0-9_.-]+)/", v + "/")}

