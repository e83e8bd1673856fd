# Default Snakemake profile of the workflow (picked up automatically by `snakemake`).
# rerun-incomplete: after an interruption (Ctrl-C, a killed session) the jobs whose
# outputs were left incomplete are rerun instead of stopping with an error.
rerun-incomplete: true
printshellcmds: true
# greedy job selection: the ILP one (Snakemake's default) cost 148 CPU-s and 1.17x the wall
# of the default workflow, same results (benchmarks/RESULTS.md, section i)
scheduler: greedy
# Snakemake wakes its scheduler once per rate-limit timespan while jobs wait, and each
# wake-up re-evaluates the params of every ready job (job_scheduler: reset_params_and_
# resources, then job selection): with hundreds of NVE jobs ready (the paper config) that
# was the process's ~14% of a core (py-spy, 2026-12-17). A 10 s timespan wakes it a tenth
# as often; a finishing job still wakes it at once, so no job starts later.
max-jobs-per-timespan: "1000/10s"
