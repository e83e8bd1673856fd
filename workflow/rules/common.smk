# Helpers shared by the rules: the config check, network lookup, the products' registry.
# Parsing builds nothing: names resolve through springflow.networks, dt is checked against
# cheap bounds (springflow.config.check_scene_dt).

import functools
import os
import re

import springflow.config as sfc
from springflow import integrity, layout, networks
from springflow.defaults import lammps_params, section
from springflow.products import PRODUCTS, enabled_products
from springflow import costs
from springflow.scenes import job_params, scene_cases
from springflow import pipeline

guard(sfc.check_config, config)

# every config value a job uses is a param of its rule (changing it reruns that job)
LAMMPS = section("lammps", config)
# a rule's lammps param: what changes a result (executable, ranks); the timeouts and the
# progress cadence change how a job is watched, not what it computes, so changing them
# reruns nothing (the job reads them from the config: springflow.defaults.job_lammps)
LAMMPS_PARAMS = lammps_params(config)

# the jobs record which config files they ran with (springflow.provenance)
os.environ["SPRINGFLOW_CONFIG_FILES"] = os.pathsep.join(str(f) for f in workflow.configfiles)


wildcard_constraints:
    network="|".join(k.pattern.pattern for k in networks.KINDS.values()),


def job_params(stage):
    """A rule's ``job`` param: its stage's parameters (springflow.pipeline), the
    ones its job computes from and its identity hashes; changing them reruns the job."""
    return lambda w: pipeline.stage_params(stage, config, **dict(w.items()))


def stage_outputs(stage, scene=None, **fill):
    """A rule's outputs: every file a job of ``stage`` writes, its manifest and (an NVE
    rule) its scene's observable files included, the folders it keeps as directory()
    (springflow.pipeline); ``fill``: wildcards the rule fixes (a product's name)."""
    out = {**pipeline.outputs_of(stage, config, scene),
           **{k: directory(v) for k, v in pipeline.STAGES[stage].kept.items()}}
    for key, value in fill.items():
        out = {k: v.replace(f"{{{key}}}", value) for k, v in out.items()}
    return out


def reads(inputs):
    """A rule's input: ``inputs`` ({name: path or [paths]}, or a function of the wildcards
    returning it) and, as the group job_files, every other file the jobs that wrote them
    wrote (their manifests, a run's observable files, kept folders): deleting any file of
    a job reruns that job and what reads it."""
    def of(w):
        named = inputs(w) if callable(inputs) else inputs
        paths = [p for v in named.values() for p in ([v] if isinstance(v, str) else v)]
        return {**named, pipeline.JOB_FILES: pipeline.job_files(paths, config)}

    return of


def stage_inputs(stage, **fixed):
    """A rule's input function: what a job of ``stage`` reads (springflow.pipeline),
    with :func:`reads`' job_files; ``fixed``: wildcards the rule fixes (a product's name)."""
    return reads(lambda w: pipeline.inputs_of(stage, config, **dict(w.items()), **fixed))


def network_spec(name):
    return networks.resolve(name, config)


def search_input(name):
    """The seed-search file a searched network (kind stressfree) is built from (its
    checkpoint's output, once the search has run); none for other kinds."""
    if not networks.searched(network_spec(name)):
        return []
    return checkpoints.stress_free_search.get(network=name).output.json


def all_products():
    return [f for name in enabled_products(config) for f in layout.figure_files(name)]


@functools.cache
def every_file():
    """Every file of every job the products and the report are made from: the target
    rule all requests them, so that deleting any one makes Snakemake remake it (and what
    is made from it). Walked from the products' own inputs (a product's inputs are its
    own, not the stage registry's)."""
    read = [p for name in enabled_products(config)
            for v in PRODUCTS[name].inputs(config).values() for p in v]
    return pipeline.every_file(config, [*read, *all_products(),
                                        layout.REPORT.format(ext="json")])


# resources of the nve rules (dynamics.smk)
def nve_job(scene, network):
    """(V, replicas, steps) of a scene's NVE job on ``network``, before any job runs."""
    sc = config["scenes"][scene]
    return (networks.size(network_spec(network)), sc["replicas"],
            int(round(sc["duration"] / sfc.estimated_dt(config, scene, network))))


def scene_jobs(scene):
    """(V, replicas, steps) of each network of a scene's NVE jobs (:func:`nve_job`)."""
    return [nve_job(scene, n) for n in config["scenes"][scene]["networks"]]


def scene_priority(scene):
    """The priority of a scene's NVE rule: its largest job's atom-steps (springflow.costs)."""
    return max(costs.nve_priority(*job) for job in scene_jobs(scene))


# cluster job groups (profiles/slurm: group-components; ignored in local execution): the
# jobs whose work costs less than a cluster job of their own (springflow.costs), in chunks
# of costs.GROUP_JOBS, one group id each ("small_build_0", ...). The profile's count for
# "small_build" or "small_nve" applies to every chunk (Snakemake's parent_groupids, as for a
# group with wildcards); it must be at least the chunk's size for a chunk to be one group
# job. Snakemake's own chunking (group_into_chunks) is not relied on: it merges its chunks
# again each time the DAG is updated, one group job of every small build in the end.


@functools.cache
def _small_scene(scene):
    """Whether every NVE job of ``scene`` is small on a cluster (costs.small_on_cluster)."""
    return all(costs.small_on_cluster(costs.nve_seconds(*job), LAMMPS["nprocs"])
               for job in scene_jobs(scene))


@functools.cache
def _small_groups():
    """{(stage, wildcards...): group id} of the config's small jobs (its whole tree, the
    jobs of :func:`every_file`, in sorted order: the same ids in every Snakemake process
    of the run, the one inside a group job included), each chunk's id counted under its
    group's name for the profile's group-components."""
    jobs = [job for job in map(pipeline.job_of, every_file()) if job]
    builds = sorted({w["network"] for stage, w in jobs if stage in ("build", "plan")})
    nves = sorted({(w["scene"], w["network"], w["case"]) for stage, w in jobs
                   if stage == "nve" and _small_scene(w["scene"])})
    ids = {}
    for name, kind, keys in ((costs.SMALL_BUILD, "build", builds),
                             (costs.SMALL_NVE, "nve", nves)):
        for job, k in costs.chunks([(kind, key) for key in keys]).items():
            ids[job] = f"{name}_{k}"
            workflow.parent_groupids[ids[job]] = name
    return ids


def build_group(w):
    """A network's build and plan: its chunk of the small_build group. A network outside
    the config's tree (a target named by hand) has a group of its own, its build and plan:
    no chunk grows past costs.GROUP_JOBS."""
    return _small_groups().get(("build", w.network), f"{costs.SMALL_BUILD}_{w.network}")


def scene_group(scene):
    """For a scene whose every job is small on a cluster, its jobs' group (their chunk's
    id, from the job's wildcards; a job outside the config's tree a group of its own);
    else no group."""
    if not _small_scene(scene):
        return None
    return lambda w: _small_groups().get(("nve", (scene, w.network, w.case)),
                                         f"{costs.SMALL_NVE}_{scene}_{w.network}_{w.case}")


def nve_minutes(w):
    return costs.nve_minutes(*nve_job(w.scene, w.network))

