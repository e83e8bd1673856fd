"""The workflow's stages, each named once: its record, its parameters and its adapter.

A stage's *record* is the file its manifest sits beside (:mod:`springflow.integrity`);
its *parameters* are what its job computes its outputs from, computed from the config by
one function that the rule (``params: job=...``) and every reader that checks a job's
identity both call; its *adapter* is the function of :mod:`springflow.stages` (or of the
products and the report) that the one job runner (:mod:`springflow.stages.job`) calls with
the job. The rules (``workflow/rules/*.smk``) name the stage; the files each job writes
are the rule's declared outputs.

Kept free of heavy imports: the rules read it at parse time and every job's process
imports it before its stage's own modules.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from .. import layout


@dataclass(frozen=True)
class Stage:
    """One stage of the workflow.

    Attributes
    ----------
    name : the stage's name in identities (``stage`` of a manifest)
    record : :mod:`springflow.layout` pattern of its record, its wildcards in braces
    output : the name of the record among the rule's outputs
    run : ``"module:function"`` of its adapter, imported only by the stage's own jobs
    params : ``(config, **wildcards) -> dict``, the parameters its identity hashes; None:
        a stage whose identity is its name alone (the report)
    """

    name: str
    record: str
    output: str
    run: str
    params: Callable[..., dict] | None = None


def _spec(config: dict, **w) -> dict:
    from .. import networks

    return networks.resolve(w["network"], config)


def _build(config, **w):
    return {"spec": _spec(config, **w)}


def _minimize(config, **w):
    from ..defaults import section

    return {"spec": _spec(config, **w), "relaxation": section("relaxation", config)}


def _modes(config, **w):
    from ..defaults import section

    return {"modes": section("modes", config)}


def _search(config, **w):
    from ..defaults import section

    return {**_minimize(config, **w), "search": section("stress_free_search", config)}


def _method(config, **w):
    from ..defaults import section

    return {"study": section("stress_free_study", config),
            "relaxation": section("relaxation", config)}


def _relax_path(config, **w):  # the path label names its minimizer and dl_c
    from ..defaults import section

    return {"path": w["path"], "thresholds": section("modes", config)["soft_thresholds"]}


def _work_precision(config, **w):  # one network's sweep: not the list of networks
    from ..defaults import section

    sweep = {k: v for k, v in section("work_precision", config).items()
             if k in ("gamma", "dt", "duration", "thermo_every")}
    return {"spec": _spec(config, **w), "sweep": sweep}


def _stability(config, **w):
    from ..defaults import section

    return {"options": section("stability", config),
            "error_coefficient": section("integrator", config)["error_coefficient"]}


def _nve(config, **w):
    from ..defaults import section
    from ..scenes import job_params

    return {"scene": job_params(config["scenes"][w["scene"]], w["case"]),
            "spec": _spec(config, **w),
            "error_coefficient": section("integrator", config)["error_coefficient"]}


def _product(config, **w):
    from ..products import PRODUCTS

    return PRODUCTS[w["product"]].options(config)


STAGES: dict[str, Stage] = {s.name: s for s in (
    Stage("build", layout.MESH + "/topology.json", "info",
          "springflow.stages.files:build_mesh_files", _build),
    Stage("plan", layout.PLAN, "json", "springflow.stages.files:plan_files", _build),
    Stage("minimize", layout.RELAXED + "/relax.json", "info",
          "springflow.stages.relaxation:relax_files", _minimize),
    Stage("modes", layout.MODES, "json", "springflow.stages.modes:modes_files", _modes),
    Stage("search", layout.SEARCH, "json", "springflow.stages.relaxation:search_files",
          _search),
    Stage("method", layout.METHOD, "json", "springflow.stages.relaxation:method_files",
          _method),
    Stage("relax_path", layout.RELAX_PATH, "json",
          "springflow.stages.relaxation:relax_path_files", _relax_path),
    Stage("work_precision", layout.WORK_PRECISION_ROWS, "rows",
          "springflow.stages.numerics:work_precision_files", _work_precision),
    Stage("stability", layout.STABILITY_ROWS, "rows",
          "springflow.stages.numerics:stability_files", _stability),
    Stage("nve", layout.RUN, "run", "springflow.stages.nve:run_scene_files", _nve),
    Stage("product", layout.FIGURE.format(product="{product}", ext="json"), "json",
          "springflow.products.base:make_job", _product),
    Stage("report", layout.REPORT.format(ext="json"), "json",
          "springflow.report:report_job"),
)}
"""Every stage, by name."""


def stage_params(stage: str, config: dict, **w) -> dict:
    """The parameters a job of ``stage`` with wildcards ``w`` computes its outputs from:
    the rule's ``job`` param and the stage's identity come from here."""
    try:
        fn = STAGES[stage].params
    except KeyError:
        raise ValueError(f"unknown stage {stage!r}") from None
    return {} if fn is None else fn(config, **w)


def relax_path(config: dict, label: str) -> dict:
    """The relaxation path with file label ``label`` (declared by the product that has a
    ``relax_path_spec``)."""
    from ..products import PRODUCTS

    for product in PRODUCTS.values():
        if hasattr(product, "relax_path_spec"):
            if (spec := product.relax_path_spec(config, label)) is not None:
                return spec
    raise ValueError(f"no relaxation path is labelled {label!r}")


def nve_files(observables) -> dict[str, str]:
    """{output name: path pattern} of every file an NVE job of a scene with
    ``observables`` writes beside its record (:mod:`springflow.lammps.observables`)."""
    from ..lammps.observables import run_files

    folder = layout.NVE_WORKDIR
    return {name.replace(".", "_"): f"{folder}/{name}" for name in run_files(observables)}
