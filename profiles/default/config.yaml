# Snakemake's default workflow profile: every `snakemake` run of this workflow reads it
# (override with --workflow-profile none, or per key on the command line).
# The greedy job selection instead of the ILP one: measured on the default workflow in one
# sitting (benchmarks/RESULTS.md, section i), the ILP solver's CBC process and Snakemake's
# own scheduling took 148 CPU-s more and the run 1.17x longer (8 min 36 s against 7 min 22 s),
# with the same results; the jobs here need no optimized selection (one core each, no
# temp files).
scheduler: greedy
