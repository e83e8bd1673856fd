# The stress-free study's rest-length continuation at the paper's sizes: config.yaml with
# 20 networks per V and the (7,q) sizes, run once for the two continuation methods only
# (the other methods and the study's own relaxations are not targeted):
#   snakemake --cores 2 --configfile $PWD/config.yaml $PWD/config.continuation.yaml \
#     --directory <elsewhere> \
#     $(python -m springflow.stress_free_scale targets config.continuation.yaml)
#   python -m springflow.stress_free_scale record <elsewhere> --out docs/stress-free-scale.json
# The results page shows the record (`--stress-free-scale docs/stress-free-scale.json`).
stress_free_study:
  seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
  method_sizes: [100, 200, 492, 672, 1092, 1472]
  cpu_budget_s: 300.0   # per (method, V): 20 networks where they fit, fewer at large V
