# springflow: geometry and dynamics of spring networks of spherical topology.
# `snakemake --cores 2` regenerates every product under results/figures/.

from snakemake.utils import min_version, validate

min_version("8.20")

configfile: "config.yaml"

validate(config, "workflow/schemas/config.schema.yaml")

report: "workflow/report/workflow.rst"

include: "workflow/rules/common.smk"
include: "workflow/rules/mesh.smk"
include: "workflow/rules/minimize.smk"
include: "workflow/rules/dynamics.smk"
include: "workflow/rules/numerics.smk"
include: "workflow/rules/products.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        all_products(),
        layout.REPORT.format(ext="json"),
    default_target: True
