"""The workflow's stages, each named once: its record, its parameters and its adapter.

A stage's *record* is the file its manifest sits beside (:mod:`springflow.integrity`);
its *parameters* are what its job computes its outputs from, computed from the config by
one function that the rule (``params: job=...``) and every reader that checks a job's
identity both call; its *adapter* is the function of :mod:`springflow.stages` (or of the
products and the report) that the one job runner (:mod:`springflow.stages.job`) calls with
the job. The rules (``workflow/rules/*.smk``) name the stage; the files each job writes
are the rule's declared outputs.

Kept free of heavy imports, and below :mod:`springflow.integrity` (which reads its record
patterns): the rules read it at parse time and every job's process imports it before its
stage's own modules.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from . import layout


@dataclass(frozen=True)
class Stage:
    """One stage of the workflow.

    Attributes
    ----------
    name : the stage's name in identities (``stage`` of a manifest)
    outputs : {output name: :mod:`springflow.layout` pattern} of every file its job writes
        (wildcards in braces; the NVE stage adds its scene's observable files,
        :func:`outputs_of`), the manifest aside
    record : the name of the record among ``outputs`` (its manifest is written beside it)
    run : ``"module:function"`` of its adapter, imported only by the stage's own jobs
    params : ``(config, **wildcards) -> dict``, the parameters its identity hashes
    has_params : whether its identity has a parameter hash (False: its name and
        wildcards alone, the report); a product's parameters are its options, computed by
        the product itself (:mod:`springflow.products`), never here
    kept : {output name: pattern} of the LAMMPS working folders it keeps (declared as
        directory outputs; their files are listed in its manifest)
    inputs : ``(config, **wildcards) -> {name: path or [paths]}``, the files its job reads
        (the rule's named inputs; None: it reads none)
    workdir : pattern of its job's LAMMPS working folder (None: it runs no LAMMPS)
    scripts : names (glob patterns) of the LAMMPS input scripts in ``lammps_inputs/`` its
        job runs or includes; their content is among its parameters
        (:func:`stage_params`), so that editing one reruns the jobs that read it
    """

    name: str
    outputs: dict
    record: str
    run: str
    params: Callable[..., dict] | None = None
    kept: dict = field(default_factory=dict)
    inputs: Callable[..., dict] | None = None
    workdir: str | None = None
    has_params: bool | None = None
    scripts: tuple[str, ...] = ()

    @property
    def hashed(self) -> bool:
        """Whether the stage's identity carries the hash of its parameters."""
        return self.params is not None if self.has_params is None else self.has_params

    @property
    def record_pattern(self) -> str:
        return self.outputs[self.record]


def _spec(config: dict, **w) -> dict:
    from . import networks

    return networks.resolve(w["network"], config)


def _build(config, **w):
    return {"spec": _spec(config, **w)}


def _minimize(config, **w):
    from . import networks
    from .defaults import relaxation_for, section

    spec = _spec(config, **w)
    return {"spec": spec, "relaxation": relaxation_for(
        section("relaxation", config), spec["kind"], networks.size(spec))}


def _modes(config, **w):
    from .defaults import section

    return {"modes": section("modes", config)}


def _search(config, **w):
    from .defaults import section

    return {**_minimize(config, **w), "search": section("stress_free_search", config)}


def _method(config, **w):
    from .defaults import relaxation_for, section

    return {"study": section("stress_free_study", config),  # it relaxes amorphous networks
            "relaxation": relaxation_for(section("relaxation", config), "amorphous",
                                         int(w["size"]))}


def _relax_path(config, **w):  # the path label names its minimizer and dl_c
    from .defaults import section

    return {"path": w["path"], "thresholds": section("modes", config)["soft_thresholds"]}


def _work_precision(config, **w):  # one network's sweep: not the list of networks
    from .defaults import section

    sweep = {k: v for k, v in section("work_precision", config).items()
             if k in ("gamma", "dt", "duration", "thermo_every")}
    return {"spec": _spec(config, **w), "sweep": sweep}


def _stability(config, **w):
    from .defaults import section

    return {"options": section("stability", config),
            "error_coefficient": section("integrator", config)["error_coefficient"]}


def _nve(config, **w):
    from .defaults import section
    from .scenes import job_params

    out = {"scene": job_params(config["scenes"][w["scene"]], w["case"]),
           "spec": _spec(config, **w),
           "error_coefficient": section("integrator", config)["error_coefficient"]}
    # named only where it is off with energies: the identities of every other run stay
    if "energies" in config["scenes"][w["scene"]]["observables"] and \
            not writes_virial(config, w["scene"]):
        out["virial"] = False
    return out


def writes_virial(config: dict, scene: str) -> bool:
    """Whether the runs of ``scene`` write the virial observables (with the energies):
    only where an enabled product reads them
    (:func:`springflow.lammps.observables.virial_scenes`)."""
    from .lammps.observables import virial_scenes

    return "energies" in config["scenes"][scene]["observables"] and \
        scene in virial_scenes(config)



def _built(config, **w) -> dict:
    return {"mesh": f"{layout.MESH.format(network=w['network'])}/mesh.npz",
            "topology": f"{layout.MESH.format(network=w['network'])}/topology.json"}


def _relaxed(config, **w) -> dict:
    return {"data": f"{layout.RELAXED.format(network=w['network'])}/minimized.data",
            "relax": f"{layout.RELAXED.format(network=w['network'])}/relax.json"}


def _search_input(config, **w) -> dict:
    from . import networks

    if not networks.searched(_spec(config, **w)):
        return {}
    return {"search": layout.SEARCH.format(network=w["network"])}


def _modes_inputs(config, **w) -> dict:
    return {**_built(config, **w), **_relaxed(config, **w)}


def _stability_inputs(config, **w) -> dict:
    from .defaults import section

    roles = stability_networks(section("stability", config)["large_p"])
    return {**{r: f"{layout.MESH.format(network=n)}/mesh.npz" for r, n in roles.items()},
            "topologies": [f"{layout.MESH.format(network=n)}/topology.json"
                           for n in roles.values()]}


def _nve_inputs(config, **w) -> dict:
    out = _relaxed(config, **w)
    if "dt" not in config["scenes"][w["scene"]]:  # dt chosen by the job from the budget
        out["plan"] = layout.PLAN.format(network=w["network"])
    return out


MINIMIZE_SCRIPTS = ("in.minimize", "in.setup", "in.anneal")
"""The input scripts of a LAMMPS minimization (:mod:`springflow.minimize`)."""
NVE_SCRIPTS = ("in.nve", "in.setup", "in.retire", "obs.*")
"""The input scripts of an NVE run (:mod:`springflow.simulate`), every observable's."""


def scripts_dir() -> Path:
    """``lammps_inputs/`` of the package (:data:`springflow.lammps.process.INPUTS_DIR`,
    which the runner starts its scripts from)."""
    from .lammps.process import INPUTS_DIR

    return INPUTS_DIR


@functools.cache
def scripts_digest(patterns: tuple[str, ...]) -> dict:
    """{script name: sha256 of its bytes} of the input scripts ``patterns`` name (every
    pattern must match one at least): the content a LAMMPS job's identity carries."""
    import hashlib

    out = {}
    for pattern in patterns:
        found = sorted(scripts_dir().glob(pattern))
        if not found:
            raise ValueError(f"no LAMMPS input script {pattern!r} in {scripts_dir().name}/")
        out.update({f.name: hashlib.sha256(f.read_bytes()).hexdigest() for f in found})
    return dict(sorted(out.items()))


STAGES: dict[str, Stage] = {s.name: s for s in (
    Stage("build", {"data": f"{layout.MESH}/network.data", "mesh": f"{layout.MESH}/mesh.npz",
                    "info": f"{layout.MESH}/topology.json"}, "info",
          "springflow.stages.files:build_mesh_files", _build, inputs=_search_input),
    Stage("plan", {"json": layout.PLAN}, "json", "springflow.stages.files:plan_files", _build,
          inputs=_built),
    Stage("minimize", {"data": f"{layout.RELAXED}/minimized.data",
                       "info": f"{layout.RELAXED}/relax.json"}, "info",
          "springflow.stages.relaxation:relax_files", _minimize,
          kept={"lammps": layout.RELAX_WORKDIR}, inputs=_built, workdir=layout.RELAX_WORKDIR,
          scripts=MINIMIZE_SCRIPTS),
    Stage("modes", {"json": layout.MODES}, "json", "springflow.stages.modes:modes_files",
          _modes, inputs=_modes_inputs),
    Stage("search", {"json": layout.SEARCH}, "json",
          "springflow.stages.relaxation:search_files", _search, workdir=layout.SEARCH_WORKDIR,
          scripts=MINIMIZE_SCRIPTS),
    Stage("method", {"json": layout.METHOD}, "json",
          "springflow.stages.relaxation:method_files", _method, workdir=layout.METHOD_WORKDIR,
          scripts=MINIMIZE_SCRIPTS),
    Stage("relax_path", {"json": layout.RELAX_PATH}, "json",
          "springflow.stages.relaxation:relax_path_files", _relax_path, inputs=_built,
          workdir=layout.RELAX_PATH_WORKDIR, scripts=MINIMIZE_SCRIPTS),
    Stage("work_precision", {"rows": layout.WORK_PRECISION_ROWS}, "rows",
          "springflow.stages.numerics:work_precision_files", _work_precision,
          kept={"lammps": layout.WORK_PRECISION_WORKDIR}, inputs=_relaxed,
          workdir=layout.WORK_PRECISION_WORKDIR, scripts=NVE_SCRIPTS),
    Stage("stability", {"rows": layout.STABILITY_ROWS}, "rows",
          "springflow.stages.numerics:stability_files", _stability,
          kept={"lammps": layout.STABILITY_WORKDIR}, inputs=_stability_inputs,
          workdir=layout.STABILITY_WORKDIR, scripts=MINIMIZE_SCRIPTS + NVE_SCRIPTS),
    Stage("nve", {"run": layout.RUN}, "run", "springflow.stages.nve:run_scene_files", _nve,
          inputs=_nve_inputs, workdir=layout.NVE_WORKDIR, scripts=NVE_SCRIPTS),
    # a product's parameters (its options) and inputs are its own (springflow.products):
    # the product rules take them from the products' registry
    Stage("product", {e.split(".")[0]: layout.FIGURE.replace("{ext}", e)
                      for e in layout.FIGURE_EXTS},
          "json", "springflow.products.base:make_job", has_params=True),
    Stage("report", {"md": layout.REPORT.format(ext="md"),
                     "html": layout.REPORT.format(ext="html"),
                     "json": layout.REPORT.format(ext="json"),
                     "summary": layout.REPORT.format(ext="summary.png")}, "json",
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
    if fn is None:
        raise ValueError(f"stage {stage!r}: its parameters are not the registry's "
                         "(a product's are its options: springflow.products)")
    out = fn(config, **w)
    if STAGES[stage].scripts:
        out["lammps_inputs"] = scripts_digest(STAGES[stage].scripts)
    return out


def stability_networks(large_p: int) -> dict[str, str]:
    """{role: canonical name} of the networks the stability stage runs."""
    from . import networks
    from .numerics import STABILITY_NETWORKS

    specs = {**STABILITY_NETWORKS, "large": {"kind": "regular", "p": large_p, "q": 0}}
    return {role: networks.canonical_name(s) for role, s in specs.items()}


JOB_FILES = "job_files"
"""The input group of a rule that holds the other files of the jobs its inputs come from
(:func:`job_files`): read or vouched for by the job's checked reads, never named by it."""


def outputs_of(stage: str, config: dict | None = None, scene: str | None = None) -> dict:
    """{output name: pattern} of every file a job of ``stage`` writes: the stage's outputs,
    its manifest, and (the NVE stage, given ``scene``) every file of the scene's
    observables (:mod:`springflow.lammps.observables`). The kept folders aside."""
    st = STAGES[stage]
    out = {**st.outputs, "manifest": st.record_pattern + layout.MANIFEST_SUFFIX}
    if stage == "nve" and scene is not None:
        from .lammps.observables import run_files

        folder = layout.NVE_WORKDIR
        out.update({n.replace(".", "_"): f"{folder}/{n}" for n in
                    run_files(config["scenes"][scene]["observables"],
                              virial=writes_virial(config, scene))})
    return out


@functools.lru_cache(maxsize=1)
def _matchers() -> list[tuple[str, re.Pattern]]:
    out = []
    for name, st in STAGES.items():
        for pattern in st.outputs.values():
            parts = re.split(r"(\{\w+\})", pattern)
            seen: set[str] = set()
            rx = ""
            for p in parts:
                if p.startswith("{"):
                    key = p[1:-1]
                    rx += f"(?P={key})" if key in seen else f"(?P<{key}>[^/]+)"
                    seen.add(key)
                else:
                    rx += re.escape(p)
            out.append((name, re.compile(rx + "$")))
    return out


def job_of(path: str) -> tuple[str, dict] | None:
    """(stage, wildcards) of the job that writes ``path`` (a path of the workflow's
    layout), or None."""
    for name, rx in _matchers():
        if m := rx.match(str(path)):
            return name, m.groupdict()
    return None


def files_of_job(stage: str, w: dict, config: dict) -> list[str]:
    """Every file and kept folder the job of ``stage`` with wildcards ``w`` writes."""
    patterns = {**outputs_of(stage, config, w.get("scene")), **STAGES[stage].kept}
    return [p.format(**w) for p in patterns.values()]


def job_files(paths, config: dict) -> list[str]:
    """Every file and kept folder the jobs that wrote ``paths`` wrote beside them (their
    manifests included), but ``paths`` themselves: a rule's :data:`JOB_FILES` input, so
    that deleting any file a job wrote makes Snakemake rerun that job, and every job that
    reads from it."""
    paths = [str(p) for p in paths]
    out: dict[str, None] = {}
    for p in paths:
        found = job_of(p)
        if found is None:
            continue
        out.update(dict.fromkeys(files_of_job(*found, config)))
    return [p for p in out if p not in set(paths)]


def inputs_of(stage: str, config: dict, **w) -> dict:
    """{name: path or [paths]} of what a job of ``stage`` with wildcards ``w`` reads."""
    fn = STAGES[stage].inputs
    return {} if fn is None else fn(config, **w)


def every_file(config: dict, roots) -> list[str]:
    """Every file and kept folder of every job ``roots`` (paths of the layout) are made
    from, the roots' own jobs included: the workflow's whole tree under ``config``, so
    that a target of them all makes Snakemake remake any one of them that is deleted
    (Snakemake 7.7 and later remake a deleted intermediate only when it is requested)."""
    seen: set[tuple] = set()
    out: dict[str, None] = {}
    todo = [str(p) for p in roots]
    while todo:
        found = job_of(todo.pop())
        if found is None:
            continue
        stage, w = found
        key = (stage, tuple(sorted(w.items())))
        if key in seen:
            continue
        seen.add(key)
        out.update(dict.fromkeys(files_of_job(stage, w, config)))
        for v in inputs_of(stage, config, **w).values():
            todo += [v] if isinstance(v, str) else list(v)
    return list(out)
