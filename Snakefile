# springflow: geometry and dynamics of spring networks of spherical topology.
# `snakemake --cores 2` regenerates every product under results/figures/.

from snakemake.utils import min_version, validate

min_version("8.20")

configfile: "config.yaml"

from springflow.configfiles import check_config_files, check_schema, guard

# config errors as one line (no traceback): first what could hang or mislead a walk of the
# values (alias bombs, repeated keys), then the schema (key path first), then Snakemake's
# own validation, which fills the defaults
guard(check_config_files, workflow.configfiles)
guard(check_schema, config, f"{workflow.basedir}/workflow/schemas/config.schema.yaml")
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
        every_file(),
    default_target: True
