# Default Snakemake profile of the workflow (picked up automatically by `snakemake`).
# rerun-incomplete: after an interruption (Ctrl-C, a killed session) the jobs whose
# outputs were left incomplete are rerun instead of stopping with an error.
rerun-incomplete: true
printshellcmds: true
