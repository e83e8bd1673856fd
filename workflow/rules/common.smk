# Helpers shared by the rules: the config check, network lookup, the products' registry.
# Parsing builds nothing: names resolve through springflow.networks, dt is checked against
# cheap bounds (springflow.config.check_scene_dt).

import os
import re

import springflow.config as sfc
from springflow import integrity, layout, networks
from springflow.defaults import lammps_params, section
from springflow.products import PRODUCTS, enabled_products
from springflow import costs
from springflow.scenes import job_params, scene_cases
from springflow.stages import registry
from springflow.stages.numerics import stability_networks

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
    """A rule's ``job`` param: its stage's parameters (springflow.stages.registry), the
    ones its job computes from and its identity hashes; changing them reruns the job."""
    return lambda w: registry.stage_params(stage, config, **dict(w.items()))


def manifest(path):
    """The manifest a job writes beside its record (springflow.integrity): a declared
    output like every file the job writes."""
    return path + integrity.SUFFIX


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


# inputs and resources of the nve rule (dynamics.smk)
def nve_inputs(w):
    inputs = {"data": f"{layout.RELAXED.format(network=w.network)}/minimized.data",
              "relax": f"{layout.RELAXED.format(network=w.network)}/relax.json"}
    if "dt" not in config["scenes"][w.scene]:  # dt chosen by the job from the budget
        inputs["plan"] = layout.PLAN.format(network=w.network)
    return inputs


def nve_minutes(w):
    sc = config["scenes"][w.scene]
    steps = int(round(sc["duration"] / sfc.estimated_dt(config, w.scene, w.network)))
    return costs.nve_minutes(networks.size(network_spec(w.network)), sc["replicas"], steps)


# inputs of the stability_cases rule (numerics.smk)
def stability_meshes():
    roles = stability_networks(section("stability", config)["large_p"])
    return {role: f"{layout.MESH.format(network=n)}/mesh.npz" for role, n in roles.items()}


def stability_topologies():
    roles = stability_networks(section("stability", config)["large_p"])
    return [f"{layout.MESH.format(network=n)}/topology.json" for n in roles.values()]
