# Default Snakemake profile of the workflow (picked up automatically by `snakemake`).
# rerun-incomplete: after an interruption (Ctrl-C, a killed session) the jobs whose
# outputs were left incomplete are rerun instead of stopping with an error.
rerun-incomplete: true
printshellcmds: true
# greedy job selection: the ILP one (Snakemake's default) cost 148 CPU-s and 1.17x the wall
# of the default workflow, same results (benchmarks/RESULTS.md, section i)
scheduler: greedy
