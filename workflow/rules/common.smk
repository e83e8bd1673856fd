# Helpers shared by the rules: network lookup and the list of products.

import springflow.config as sfc

sfc.check_duplicate_keys(workflow.configfiles)
sfc.check_config(config)

LAMMPS = config.get("lammps", {})


def network_spec(name):
    return sfc.resolve_network(name, config)


def all_products():
    out = expand("results/figures/shapes.{ext}", ext=["png", "pdf", "json"])
    if sfc.study_networks(config):
        out += expand("results/figures/stress_free_study.{ext}", ext=["png", "pdf", "json"])
    for product in ("energy_ratio", "spectra", "crumpling", "speeds", "speeds_gaussian",
                    "work_precision", "stability"):
        if config.get(product):
            out += expand(f"results/figures/{product}.{{ext}}", ext=["png", "pdf", "json"])
    return out
