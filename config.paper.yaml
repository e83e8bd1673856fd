# Paper-fidelity configuration: only what differs from config.yaml. Snakemake merges it
# onto config.yaml (`snakemake --cores 2 --configfile config.paper.yaml`): nested mappings
# merge, lists and values replace. The paper's 60 crumpling replicas, its Gamma grids and
# windows; longer scans of the energies and definitions issues. Predicted cost:
# `python benchmarks/predict_cost.py config.paper.yaml` (merges the same way). The crumpling
# scenes run the sequential design (docs/methods.md).
stress_free_study:
  sizes: [50, 100, 200, 400, 800]
  seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
  method_sizes: [100, 200, 400]   # the methods of config.yaml, within 120 CPU-s each; at
                                  # V = 800 that budget bought one attempt per method (378 s)
  cpu_budget_s: 120.0   # per (method, V)
scenes:
  energy_ratio:
    replicas: 8                # 16 in the previous reference, whose claims reading this scene
                               # were decided at least 2.5 half-widths from their bands (the
                               # nearest, strain_law: 0.025 against 0.010, 4.9 sigma; 3.5 at
                               # half the replicas) or inconclusive (docs/methods.md)
    duration: 1000.0
  energy_paper_dt:
    duration: 1000.0          # the paper's 1e7 steps at dt = 1e-4
  spectra_table:
    networks: [regular_p7_q0, regular_p7_q1, regular_p7_q2, regular_p7_q3, regular_p7_q4,
               regular_p7_q5, regular_p7_q6, regular_p7_q7, amorphous_n492_s1,
               amorphous_n792_s1, amorphous_n1002_s1, stressfree_n200, amorphous_n200_s1]
    disturbance: {gamma: [1.0e-6, 1.0e-4, 0.01, 0.1, 0.2]}
    duration: 5000.0
  crumpling:
    disturbance: {gamma: [0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18,
                                         0.2]}
    replicas: 60
    duration: 4000.0           # (7,0) at Gamma = 0.13: 18 of 60 censored at 0.25 within 2000
                               # (previous reference); the survival tail puts <= 10% at ~4000.
                               # Retirement makes the longer window cost only the replicas
                               # still uncollapsed
    observables: {frames: 250.0}   # 60 replicas: fewer frames (snapshots, bond strain)
    dt: 0.04                   # validated by the previous reference's 60-replica dt check
                               # (tau_c at 0.04 over 0.02: 1.007 [0.942, 1.077]); crumpling_dt
                               # keeps checking it against 0.02
    sequential: {batch: 15, precision: 0.05}   # docs/methods.md: the sequential design
  crumpling_dt:               # the dt check on the paper's statistics at dt 0.02: crumpling's
                              # grid from 0.12 up. Its pooled ratio counts a Gamma only where
                              # half the replicas of both arms collapse; at 0.1 and 0.11 the
                              # previous reference's arms had 0 and 0, 0.07 and 0 (the design
                              # stopped each at 15, decided below half), 3.0e9 atom-steps that
                              # could not enter it. 0.12 stays: it sits at (7,0)'s
                              # half-collapsed Gamma_c (0.120) and may count
    disturbance: {gamma: [0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.2]}
    replicas: 60
    duration: 4000.0           # crumpling's window: the pairs compare like with like
    dt: 0.02
    sequential: {batch: 15, precision: 0.05}   # docs/methods.md: the sequential design
  crumpling_amorphous:        # amorphous networks at the (7,q) sizes, two seeds each (the
                              # Gamma_c ratio compares networks "of identical number of
                              # particles"), and the V = 200 pair of the prestress comparison
    networks: [amorphous_n492_s1, amorphous_n492_s2, amorphous_n672_s1, amorphous_n672_s2,
               stressfree_n200, amorphous_n200_s1]
    # no grid point more than one step below the lowest Gamma at which any of 60 replicas
    # collapsed in the previous reference: 0.08 for V = 200 and 492 (0.04 dropped: 0 of 60
    # collapsed at 0.04 and 0.06 for every amorphous network)
    disturbance: {gamma: [0.06, 0.08, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18,
                          0.2]}
    replicas: 60
    duration: 2000.0
    dt: 0.04                   # from the energy budget; crumpling_dt checks it
    observables: {frames: 250.0}
    sequential: {batch: 15, precision: 0.05}   # docs/methods.md: the sequential design
  crumpling_amorphous_large:  # the same for V >= 792: the lowest collapsing Gamma of 60
                              # replicas was 0.1 (V = 792 and 1002), so the grid starts at 0.08
    networks: [amorphous_n792_s1, amorphous_n792_s2, amorphous_n1092_s1, amorphous_n1092_s2]
    disturbance: {kind: uniform, gamma: [0.08, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17,
                                         0.18, 0.2]}
    replicas: 60
    seed: 5
    duration: 2000.0
    dt: 0.04
    energy_tolerance: 1.0e-3
    halt_below: 0.25
    observables: {rg: 1.0, frames: 250.0}
    sequential: {batch: 15, precision: 0.05}   # docs/methods.md: the sequential design
  crumpling_family:
    disturbance: {gamma: [0.12, 0.13, 0.14, 0.15, 0.16, 0.18, 0.2]}
    replicas: 60
    duration: 2000.0
    dt: 0.04                   # from the energy budget; crumpling_dt checks it
    observables: {frames: 250.0}
    sequential: {batch: 15, precision: 0.05}   # docs/methods.md: the sequential design
  speeds:
    disturbance: {gamma: [0.001, 0.005, 0.01, 0.05, 0.1, 0.15, 0.2]}
    replicas: 16
  speeds_gaussian:
    disturbance: {mu: [0.01, 0.05, 0.1, 0.2]}
    replicas: 16
crumpling:
  scenes: [crumpling, crumpling_amorphous, crumpling_amorphous_large, crumpling_family]
