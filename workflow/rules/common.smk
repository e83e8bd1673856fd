# Helpers shared by the rules: the config check, network lookup, the products' registry.
# Parsing builds nothing: names resolve through springflow.networks, dt is checked against
# cheap bounds (springflow.config.check_scene_dt).

import os

import springflow.config as sfc
from springflow import integrity, layout, networks
from springflow.defaults import section
from springflow.products import PRODUCTS, enabled_products
from springflow import costs
from springflow.scenes import job_params, scene_cases

guard(sfc.check_config, config)

# every config value a job uses is a param of its rule (changing it reruns that job)
LAMMPS = section("lammps", config)
ERROR_COEFFICIENT = sfc.error_coefficient(config)

# the jobs record which config files they ran with (springflow.provenance)
os.environ["SPRINGFLOW_CONFIG_FILES"] = os.pathsep.join(str(f) for f in workflow.configfiles)


wildcard_constraints:
    network="|".join(k.pattern.pattern for k in networks.KINDS.values()),


def job_identity(stage):
    """A rule's ``identity`` param: what its job records in its manifest (stage, wildcards,
    the hash of its parameters; springflow.integrity), computed as every reader expects."""
    return lambda w: integrity.identity(stage, config, **dict(w.items()))


def network_spec(name):
    return networks.resolve(name, config)


def relax_path_spec(label):
    """The relaxation path with file label ``label`` (the product that declares
    relaxation paths has a ``relax_path_spec``)."""
    for product in PRODUCTS.values():
        if hasattr(product, "relax_path_spec"):
            if (spec := product.relax_path_spec(config, label)) is not None:
                return spec
    raise ValueError(f"no relaxation path is labelled {label!r}")


def search_input(name):
    """The seed-search file a searched network (kind stressfree) is built from (its
    checkpoint's output, once the search has run); none for other kinds."""
    if not networks.searched(network_spec(name)):
        return []
    return checkpoints.stress_free_search.get(network=name).output.json


def all_products():
    return [f for name in enabled_products(config) for f in layout.figure_files(name)]
