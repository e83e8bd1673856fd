"""The one runner of the workflow's jobs: any stage of :mod:`springflow.pipeline`.

A rule names its stage and gives the job its parameters (``params: job=...``, computed
by the registry); ``workflow/scripts/job.py`` turns Snakemake's job into a :class:`Job`
and calls :func:`run`, which imports the stage's adapter alone and calls it inside
:func:`springflow.integrity.job`: the job's declared inputs are recorded, and the manifest
of its declared outputs is written when the adapter returns, and only then.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from pathlib import Path

from ..pipeline import JOB_FILES, STAGES, Stage


@dataclass
class Job:
    """One job of a stage.

    Attributes
    ----------
    stage : the stage's name (:data:`springflow.pipeline.STAGES`)
    wildcards : {name: value} of the job (network, scene, case, ...)
    input, output : {name: path} (an input may be a list of paths) of the rule's declared
        inputs and outputs; the outputs are every file the job writes
    params : the stage's parameters (:func:`springflow.pipeline.stage_params`)
    config : the merged config the job runs under (provenance; the checked reads)
    workdir : the job's LAMMPS working folder (None: the stage runs no LAMMPS)
    lammps : how LAMMPS is started and watched (the config's ``lammps`` section)
    known : {path: sha256} of outputs the adapter hashed already (large dumps, hashed once)
    """

    stage: str
    wildcards: dict = field(default_factory=dict)
    input: dict = field(default_factory=dict)
    output: dict = field(default_factory=dict)
    params: dict = field(default_factory=dict)
    config: dict | None = None
    workdir: str | None = None
    lammps: dict = field(default_factory=dict)
    known: dict = field(default_factory=dict)

    @property
    def spec(self) -> Stage:
        return STAGES[self.stage]

    @property
    def record(self) -> str:
        """The job's record (its manifest is written beside it)."""
        return self.output[self.spec.record]

    @property
    def identity(self) -> dict:
        from ..integrity import identity_of

        return identity_of(self.stage, self.params, **self.wildcards)

    def outputs(self) -> list[str]:
        """Every declared output but the manifest, the record first."""
        from ..integrity import manifest_of

        manifest = str(manifest_of(self.record))
        rest = [str(p) for p in self.output.values() if str(p) not in (manifest, self.record)]
        return [self.record, *rest]

    def named(self) -> dict:
        """The declared inputs the adapter names: every group but the other files of the
        jobs they come from (:data:`springflow.pipeline.JOB_FILES`)."""
        return {k: v for k, v in self.input.items() if k != JOB_FILES}

    def inputs(self) -> list[str]:
        """Every declared input path."""
        out = []
        for v in self.input.values():
            out += [str(p) for p in v] if isinstance(v, (list, tuple)) else [str(v)]
        return out


def make_job(stage: str, config: dict, wildcards: dict | None = None, **files) -> Job:
    """A :class:`Job` of ``stage`` under ``config`` outside Snakemake (tests, API users):
    parameters from the registry, ``input``/``output``/``workdir`` as given (default
    ``workdir``: the stage's, filled from the wildcards)."""
    from ..defaults import section
    from ..pipeline import stage_params

    w = {k: str(v) for k, v in (wildcards or {}).items()}
    folder = files.get("workdir") or (STAGES[stage].workdir or "").format(**w) or None
    return Job(stage, w, dict(files.get("input") or {}), dict(files.get("output") or {}),
               stage_params(stage, config, **w), config, folder,
               section("lammps", config))


def from_snakemake(sm) -> Job:
    """The :class:`Job` of a Snakemake script's ``snakemake`` object."""
    from ..defaults import job_lammps

    params = sm.params
    wildcards = {**dict(sm.wildcards.items()), **(params.get("labels") or {})}
    folder = STAGES[params.stage].workdir
    return Job(params.stage, wildcards, _plain(sm.input), _plain(sm.output),
               dict(params.job), sm.config, folder and folder.format(**wildcards),
               job_lammps(params.get("lammps") or {}, sm.config))


def _plain(files) -> dict:
    """{name: path or [paths]} of a Snakemake Namedlist's named entries, as plain values
    (a group declared as a list stays a list, empty included)."""
    return {k: v if isinstance(v, str) else [str(p) for p in v] for k, v in files.items()}


def adapter(stage: Stage):
    """The adapter function of ``stage``, its module imported now."""
    module, name = stage.run.split(":")
    return getattr(importlib.import_module(module), name)


def run(job: Job):
    """Run ``job``'s stage: its adapter inside :func:`springflow.integrity.job`. Returns
    what the adapter returns (its record)."""
    from ..integrity import job as integrity_job

    fn = adapter(job.spec)
    for p in job.output.values():
        Path(p).parent.mkdir(parents=True, exist_ok=True)
    with integrity_job(job):
        return fn(job)
