# The sequential crumpling design and the crumpling dt the last reference validated, as an
# overlay of the paper config, for the next re-run of the reference (issue #41):
#   snakemake --cores 2 --configfile config.paper.yaml config.sequential.yaml
#   python benchmarks/predict_cost.py config.paper.yaml RATE --overlay=config.sequential.yaml \
#       --collapse=reference/paper-fidelity/products/crumpling.json
# Kept apart from config.paper.yaml until that run: the shipped reference is the paper
# config's, and its staleness test names a changed paper config as a run to redo.
# Each crumpling scene runs its 60 replicas in batches of 15, the fixed design's first
# ones, and stops a (network, Gamma) once its reading is decided (docs/methods.md: the
# sequential design; benchmarks/sequential_replay.py replays it on the shipped reference).
scenes:
  crumpling:
    dt: 0.04                   # validated by the shipped reference's 60-replica dt check
                               # (tau_c at 0.04 over 0.02: 1.007 [0.942, 1.077]); crumpling_dt
                               # keeps checking it, now against 0.02
    sequential: {batch: 15, precision: 0.05}
  crumpling_dt:                # the dt check: crumpling's grid at the dt crumpling ran before
    dt: 0.02
    sequential: {batch: 15, precision: 0.05}
  crumpling_amorphous:
    sequential: {batch: 15, precision: 0.05}
  crumpling_amorphous_large:
    sequential: {batch: 15, precision: 0.05}
  crumpling_family:
    sequential: {batch: 15, precision: 0.05}
