# The quick configuration: every product and the report on small networks, in about
# two minutes on 2 cores (`snakemake --cores 2 --directory .test`, results under
# .test/results/). tests/test_workflow.py runs the workflow on exactly this file.
networks:
  amorphous_small: {kind: amorphous, n: 30, seed: 1}
  ico: {kind: regular, p: 1, q: 0}
  chiral: {kind: regular, p: 2, q: 1}
  r20: {kind: regular, p: 2, q: 0}
  sf: {kind: stressfree, n: 30}
stress_free_search: {max_seeds: 5, cpu_budget_s: 60.0}
relaxation: {dl_c: 1.0e-10, starts: 2, anneal_steps: 1000, accept_unconverged: true}
shapes:
  networks: [amorphous_small, ico, chiral, r20]
  relaxation_paths:
    networks: [r20]
    paths:
    - {minimizer: sd, dl_c: 1.0e-05}
    - {minimizer: cg, dl_c: 1.0e-07}
    - {minimizer: sd, dl_c: 1.0e-06, stop: net_force}
stress_free_study:
  sizes: [20, 30]
  seeds: [1, 2]
  methods:
    defect_selected: {pool: 2}
  method_sizes: [30]
  cpu_budget_s: 5.0
scenes:
  ratio:
    networks: [r20, amorphous_small]
    disturbance:
      kind: uniform
      gamma: [0.05, 0.1]
    replicas: 2
    seed: 1
    duration: 20.0
    dt: 0.02
    energy_tolerance: 0.001
    observables: {energies: 0.1}
  ratio_nomom:
    networks: [r20, sf]
    disturbance:
      kind: uniform
      gamma: [0.05]
    replicas: 2
    seed: 1
    duration: 20.0
    dt: 0.02
    remove_momentum: linear+angular
    energy_tolerance: 0.001
    observables: {energies: 0.1}
  ratio_long:
    networks: [sf]
    disturbance:
      kind: uniform
      gamma: [0.05]
    replicas: 2
    seed: 1
    duration: 40.0
    dt: 0.02
    energy_tolerance: 0.001
    observables: {energies: 0.1}
  spec:
    networks: [r20]
    disturbance:
      kind: uniform
      gamma: [1.0e-06, 0.2]
    replicas: 1
    duration: 100.0
    dt: 0.02
    energy_tolerance: 0.001
    observables: {energies: 0.04}
  spec_table:
    networks: [r20, chiral]
    disturbance:
      kind: uniform
      gamma: [0.01]
    replicas: 1
    duration: 50.0
    dt: 0.02
    energy_tolerance: 0.001
    observables: {energies: 0.04}
  breathe:
    networks: [r20]
    disturbance:
      kind: breathing
      amplitude: [0.01]
    replicas: 1
    duration: 50.0
    dt: 0.02
    energy_tolerance: 0.001
    observables: {rg: 0.04}
  crumple:
    networks: [r20, amorphous_small]
    disturbance:
      kind: uniform
      gamma: [0.3, 0.6]
    replicas: 3
    duration: 60.0
    dt: 0.02
    energy_tolerance: 0.01
    halt_below: 0.2
    observables: {rg: 0.5, frames: 10.0}
    sequential: {batch: 2, precision: 0.05}   # the design's batches, merged: [2, 1] here
  crumple_dt:
    networks: [r20]
    disturbance:
      kind: uniform
      gamma: [0.3, 0.6]
    replicas: 3
    duration: 60.0
    dt: 0.05
    energy_tolerance: 0.01
    halt_below: 0.2
    observables: {rg: 0.5}
  speed:
    networks: [r20, amorphous_small]
    disturbance:
      kind: uniform
      gamma: [0.01, 0.1]
    replicas: 2
    duration: 5.0
    energy_tolerance: 0.0001
    velocity_log_per_decade: 5
    observables: {speeds: 0.05}
  speed_g:
    networks: [r20]
    disturbance:
      kind: gaussian
      mu: [0.1]
      sigma_over_mu: [0.1]
    replicas: 2
    duration: 5.0
    dt: 0.01
    energy_tolerance: 0.001
    velocity_log_per_decade: 5
    observables: {velocities: 0.01}
energy_ratio:
  series_scene: ratio
  strain_scenes: [ratio]
  late_time: 5.0
  blocks: 4
  series_scenes: [ratio, ratio_nomom]
  window_scene: ratio_long
  windows: [10.0, 30.0]
spectra:
  main_scene: spec
  table_scene: spec_table
  breathing_scene: breathe
  windows: [50, 100]
crumpling:
  scenes: [crumple]
  threshold: 0.5
  series_network: r20
  snapshot_gamma: 0.6
  dt_check: {scene: crumple_dt}
speeds: {scene: speed}
speeds_gaussian: {scene: speed_g}
work_precision:
  networks: [r20, amorphous_small]
  gamma: [0.01]
  dt: [0.01, 0.02, 0.04]
  duration: 2.0
stability: {energy_budget: 0.0001, large_p: 4}
