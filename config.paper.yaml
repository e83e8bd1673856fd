# Paper-fidelity configuration: the paper's 60 crumpling replicas, its Gamma grids and
# windows. Run with `snakemake --cores 2 --configfile config.paper.yaml` (it overrides
# the values of config.yaml). Predicted cost: `python benchmarks/predict_cost.py
# config.paper.yaml` (README, Benchmarks).
lammps:
  executable: null
  nprocs: 1
networks:
  amorphous_V100:
    kind: amorphous
    n: 100
    seed: 1
  regular_7_0:
    kind: regular
    p: 7
    q: 0
  regular_10_0:
    kind: regular
    p: 10
    q: 0
  regular_7_3:
    kind: regular
    p: 7
    q: 3
  amorphous_V1000:
    kind: amorphous
    n: 1000
    seed: 1
relaxation:
  dl_c: 1.0e-10
  minimizer: cg
  polish: fire
  maxiter: 100000
  starts: 12
  compressions:
  - 0.95
  - 0.9
  - 0.85
  jitter: 0.05
  anneal_steps: 5000
  anneal_T: 0.01
  seed: 1
  accept_unconverged: true
  multistart_max_V: 500
shapes:
  networks:
  - amorphous_V100
  - regular_7_0
  - regular_10_0
  - regular_7_3
stress_free_study:
  sizes:
  - 50
  - 100
  - 200
  - 400
  - 800
  seeds:
  - 1
  - 2
  - 3
  - 4
  - 5
  - 6
  - 7
  - 8
  - 9
  - 10
  - 11
  - 12
  - 13
  - 14
  - 15
  - 16
  - 17
  - 18
  - 19
  - 20
  method_sizes: [100, 200, 400, 800]   # the methods of config.yaml, within 300 CPU-s each
  cpu_budget_s: 300.0
scenes:
  energy_ratio:
    networks:
    - regular_7_3
    - amorphous_V1000
    disturbance:
      kind: uniform
      gamma:
      - 0.01
      - 0.1
      - 0.2
    replicas: 16
    seed: 1
    duration: 1000.0
    dt: 0.01
    energy_tolerance: 0.0001
    observables:
      energies: 0.1
  strain_law:
    networks:
    - regular_7_3
    - amorphous_V1000
    disturbance:
      kind: uniform
      gamma:
      - 0.003
      - 0.03
      - 0.05
      - 0.15
    replicas: 2
    seed: 2
    duration: 200.0
    dt: 0.01
    energy_tolerance: 0.0001
    observables:
      energies: 0.1
  spectra:
    networks:
    - regular_7_0
    disturbance:
      kind: uniform
      gamma:
      - 1.0e-06
      - 0.2
    replicas: 1
    seed: 3
    duration: 5000.0
    dt: 0.01
    energy_tolerance: 0.0001
    observables:
      energies: 0.05
  spectra_table:
    networks:
    - regular_p7_q0
    - regular_p7_q1
    - regular_p7_q2
    - regular_p7_q3
    - regular_p7_q4
    - regular_p7_q5
    - regular_p7_q6
    - regular_p7_q7
    - amorphous_n492_s1
    - amorphous_n792_s1
    - amorphous_n1002_s1
    disturbance:
      kind: uniform
      gamma:
      - 1.0e-06
      - 0.0001
      - 0.01
      - 0.1
      - 0.2
    replicas: 1
    seed: 4
    duration: 5000.0
    dt: 0.01
    energy_tolerance: 0.0001
    observables:
      energies: 0.05
  breathing:
    networks:
    - regular_7_0
    disturbance:
      kind: breathing
      amplitude:
      - 0.01
    replicas: 1
    duration: 200.0
    dt: 0.01
    energy_tolerance: 0.0001
    observables:
      rg: 0.05
  crumpling:
    networks:
    - regular_7_0
    disturbance: &id001
      kind: uniform
      gamma:
      - 0.1
      - 0.11
      - 0.12
      - 0.13
      - 0.14
      - 0.15
      - 0.16
      - 0.17
      - 0.18
      - 0.2
    replicas: 60
    seed: 5
    duration: 2000.0
    dt: 0.02
    energy_tolerance: 0.001
    halt_below: 0.25
    observables:
      rg: 1.0
      frames: 50.0
  crumpling_amorphous:
    networks:
    - amorphous_n492_s1
    - amorphous_n792_s1
    - amorphous_n1002_s1
    disturbance: *id001
    replicas: 60
    seed: 5
    duration: 2000.0
    dt: 0.02
    energy_tolerance: 0.001
    halt_below: 0.25
    observables:
      rg: 1.0
  crumpling_family:
    networks:
    - regular_p7_q1
    - regular_p7_q2
    - regular_p7_q3
    - regular_p7_q4
    - regular_p7_q5
    - regular_p7_q6
    - regular_p7_q7
    disturbance:
      kind: uniform
      gamma:
      - 0.12
      - 0.13
      - 0.14
      - 0.15
      - 0.16
      - 0.18
      - 0.2
    replicas: 60
    seed: 5
    duration: 2000.0
    dt: 0.02
    energy_tolerance: 0.001
    halt_below: 0.25
    observables:
      rg: 1.0
  speeds:
    networks:
    - regular_10_0
    - amorphous_n1002_s1
    disturbance:
      kind: uniform
      gamma:
      - 0.001
      - 0.005
      - 0.01
      - 0.05
      - 0.1
      - 0.15
      - 0.2
    replicas: 16
    seed: 6
    duration: 20.0
    dt: 0.01
    energy_tolerance: 0.0001
    velocity_log_per_decade: 10
    observables:
      velocities: 0.01
  speeds_gaussian:
    networks:
    - regular_10_0
    - amorphous_n1002_s1
    disturbance:
      kind: gaussian
      mu:
      - 0.01
      - 0.05
      - 0.1
      - 0.2
      sigma_over_mu:
      - 0.1
      - 0.25
    replicas: 16
    seed: 7
    duration: 20.0
    dt: 0.01
    energy_tolerance: 0.0001
    velocity_log_per_decade: 10
    observables:
      velocities: 0.01
modes:
  soft_thresholds:
  - 1.0e-06
  - 0.0001
energy_ratio:
  series_scene: energy_ratio
  strain_scenes:
  - energy_ratio
  - strain_law
  late_time: 50.0
  blocks: 10
spectra:
  main_scene: spectra
  table_scene: spectra_table
  breathing_scene: breathing
  fraction: 0.01
  windows:
  - 1000
  - 2000
  - 5000
crumpling:
  scenes:
  - crumpling
  - crumpling_amorphous
  - crumpling_family
  threshold: 0.5
  series_network: regular_7_0
  snapshot_gamma: 0.14
speeds:
  scene: speeds
speeds_gaussian:
  scene: speeds_gaussian
integrator:
  error_coefficient: 0.08
work_precision:
  networks:
  - regular_7_0
  - regular_10_0
  - amorphous_n492_s1
  - amorphous_n1002_s1
  gamma:
  - 1.0e-06
  - 0.01
  - 0.2
  dt:
  - 0.0025
  - 0.005
  - 0.01
  - 0.02
  - 0.04
  - 0.08
  - 0.16
  duration: 20.0
  thermo_every: 0.02
stability:
  energy_budget: 0.0001
  large_p: 32
