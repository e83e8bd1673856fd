crumpling:
  bootstrap: 500
  dt_check:
    margin: 0.1
    scene: crumpling_dt
  min_replicas_interval: 20
  plateau: 0.9
  ratio_bootstrap: 20000
  scenes:
  - crumpling
  - crumpling_amorphous
  - crumpling_amorphous_large
  - crumpling_family
  series_network: regular_7_0
  snapshot_gamma: 0.14
  threshold: 0.5
  thresholds:
  - 0.75
  - 0.5
  - 0.25
energy_ratio:
  blocks: 10
  late_time: 50.0
  series_scene: energy_ratio
  series_scenes:
  - energy_ratio
  - energy_ratio_nomom
  strain_scenes:
  - energy_ratio
  - strain_law
  window_scene: energy_ratio_long
  windows:
  - 100
  - 300
  - 1000
  - 3000
  - 9900
integrator:
  error_coefficient: 0.08
lammps:
  executable: null
  nprocs: 1
  progress_s: 10.0
  timeout_factor: 10.0
  timeout_floor_s: 600.0
modes:
  quartic_below: 0.001
  soft_thresholds:
  - 1.0e-06
  - 0.0001
networks:
  amorphous_V100:
    kind: amorphous
    n: 100
    seed: 1
  amorphous_V1000:
    kind: amorphous
    n: 1000
    seed: 1
  regular_10_0:
    kind: regular
    p: 10
    q: 0
  regular_7_0:
    kind: regular
    p: 7
    q: 0
  regular_7_3:
    kind: regular
    p: 7
    q: 3
relaxation:
  accept_unconverged: true
  anneal_T: 0.01
  anneal_steps: 5000
  compressions:
  - 0.95
  - 0.9
  - 0.85
  dl_c: 1.0e-10
  force_free_below: 1.0e-13
  force_free_kinds:
  - amorphous
  force_free_min_V: 100
  jitter: 0.05
  maxiter: 100000
  minimizer: cg
  multistart_max_V: 500
  polish: fire
  restart_above: 1.0e-09
  seed: 1
  starts: 12
scenes:
  breathing:
    disturbance:
      amplitude:
      - 0.001
      - 0.01
      - 0.1
      kind: breathing
    dt: 0.01
    duration: 200.0
    energy_tolerance: 0.0001
    networks:
    - regular_7_0
    - flatfaced_p7_q0
    observables:
      energies: 0.05
      rg: 0.05
    remove_momentum: false
    replicas: 1
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 1
    velocity_log_per_decade: 0
  crumpling:
    disturbance:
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
      kind: uniform
    dt: 0.04
    duration: 4000.0
    energy_tolerance: 0.001
    halt_below: 0.25
    networks:
    - regular_7_0
    observables:
      frames: 250.0
      rg: 1.0
    remove_momentum: false
    replicas: 60
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 5
    sequential:
      batch: 15
      precision: 0.05
    velocity_log_per_decade: 0
  crumpling_amorphous:
    disturbance:
      gamma:
      - 0.06
      - 0.08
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
      kind: uniform
    dt: 0.04
    duration: 2000.0
    energy_tolerance: 0.001
    halt_below: 0.25
    networks:
    - amorphous_n492_s1
    - amorphous_n492_s2
    - amorphous_n672_s1
    - amorphous_n672_s2
    - stressfree_n200
    - amorphous_n200_s1
    observables:
      frames: 250.0
      rg: 1.0
    remove_momentum: false
    replicas: 60
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 5
    sequential:
      batch: 15
      precision: 0.05
    velocity_log_per_decade: 0
  crumpling_amorphous_large:
    disturbance:
      gamma:
      - 0.08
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
      kind: uniform
    dt: 0.04
    duration: 2000.0
    energy_tolerance: 0.001
    halt_below: 0.25
    networks:
    - amorphous_n792_s1
    - amorphous_n792_s2
    - amorphous_n1092_s1
    - amorphous_n1092_s2
    observables:
      frames: 250.0
      rg: 1.0
    remove_momentum: false
    replicas: 60
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 5
    sequential:
      batch: 15
      precision: 0.05
    velocity_log_per_decade: 0
  crumpling_dt:
    disturbance:
      gamma:
      - 0.12
      - 0.13
      - 0.14
      - 0.15
      - 0.16
      - 0.17
      - 0.18
      - 0.2
      kind: uniform
    dt: 0.02
    duration: 4000.0
    energy_tolerance: 0.001
    halt_below: 0.25
    networks:
    - regular_7_0
    observables:
      rg: 1.0
    remove_momentum: false
    replicas: 60
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 5
    sequential:
      batch: 15
      precision: 0.05
    velocity_log_per_decade: 0
  crumpling_family:
    disturbance:
      gamma:
      - 0.12
      - 0.13
      - 0.14
      - 0.15
      - 0.16
      - 0.18
      - 0.2
      kind: uniform
    dt: 0.04
    duration: 2000.0
    energy_tolerance: 0.001
    halt_below: 0.25
    networks:
    - regular_p7_q1
    - regular_p7_q2
    - regular_p7_q3
    - regular_p7_q4
    - regular_p7_q5
    - regular_p7_q6
    - regular_p7_q7
    observables:
      frames: 250.0
      rg: 1.0
    remove_momentum: false
    replicas: 60
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 5
    sequential:
      batch: 15
      precision: 0.05
    velocity_log_per_decade: 0
  energy_paper_dt:
    disturbance:
      gamma:
      - 0.1
      kind: uniform
    dt: 0.0001
    duration: 1000.0
    energy_tolerance: 1.0e-06
    networks:
    - regular_p7_q0
    observables: {}
    remove_momentum: false
    replicas: 1
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 8
    thermo_every: 0.01
    velocity_log_per_decade: 0
  energy_ratio:
    disturbance:
      gamma:
      - 1.0e-05
      - 0.0001
      - 0.01
      - 0.1
      - 0.2
      kind: uniform
    dt: 0.01
    duration: 1000.0
    energy_tolerance: 0.0001
    networks:
    - regular_7_3
    - amorphous_V1000
    - stressfree_n200
    - amorphous_n200_s1
    observables:
      energies: 0.1
      rg: 1.0
    remove_momentum: false
    replicas: 8
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 1
    velocity_log_per_decade: 0
  energy_ratio_long:
    disturbance:
      gamma:
      - 0.0001
      - 0.01
      kind: uniform
    dt: 0.02
    duration: 10000.0
    energy_tolerance: 0.001
    networks:
    - regular_7_3
    - stressfree_n200
    observables:
      energies: 0.5
    remove_momentum: false
    replicas: 2
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 1
    velocity_log_per_decade: 0
  energy_ratio_nomom:
    disturbance:
      gamma:
      - 1.0e-05
      - 0.0001
      - 0.01
      - 0.1
      - 0.2
      kind: uniform
    dt: 0.01
    duration: 500.0
    energy_tolerance: 0.0001
    networks:
    - regular_7_3
    - amorphous_V1000
    - stressfree_n200
    observables:
      energies: 0.1
      rg: 1.0
    remove_momentum: linear+angular
    replicas: 4
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 1
    velocity_log_per_decade: 0
  spectra:
    disturbance:
      gamma:
      - 1.0e-06
      - 0.2
      kind: uniform
    dt: 0.01
    duration: 5000.0
    energy_tolerance: 0.0001
    networks:
    - regular_7_0
    observables:
      energies: 0.01
    remove_momentum: false
    replicas: 1
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 3
    velocity_log_per_decade: 0
  spectra_table:
    disturbance:
      gamma:
      - 1.0e-06
      - 0.0001
      - 0.01
      - 0.1
      - 0.2
      kind: uniform
    dt: 0.01
    duration: 5000.0
    energy_tolerance: 0.0001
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
    - stressfree_n200
    - amorphous_n200_s1
    observables:
      energies: 0.05
    remove_momentum: false
    replicas: 1
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 4
    velocity_log_per_decade: 0
  speeds:
    disturbance:
      gamma:
      - 0.001
      - 0.005
      - 0.01
      - 0.05
      - 0.1
      - 0.15
      - 0.2
      kind: uniform
    dt: 0.01
    duration: 20.0
    energy_tolerance: 0.0001
    networks:
    - regular_10_0
    - amorphous_n1002_s1
    - stressfree_n200
    - amorphous_n200_s1
    observables:
      speeds: 0.01
    remove_momentum: false
    replicas: 16
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 6
    velocity_log_per_decade: 10
  speeds_gaussian:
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
    dt: 0.01
    duration: 20.0
    energy_tolerance: 0.0001
    networks:
    - regular_10_0
    - amorphous_n1002_s1
    observables:
      speeds: 0.01
    remove_momentum: false
    replicas: 16
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 7
    velocity_log_per_decade: 10
  strain_law:
    disturbance:
      gamma:
      - 0.003
      - 0.03
      - 0.05
      - 0.15
      kind: uniform
    dt: 0.01
    duration: 200.0
    energy_tolerance: 0.0001
    networks:
    - regular_7_3
    - amorphous_V1000
    observables:
      energies: 0.1
      rg: 1.0
    remove_momentum: false
    replicas: 2
    residual_fraction: 0.001
    retire_every: 10.0
    seed: 2
    velocity_log_per_decade: 0
shapes:
  networks:
  - amorphous_V100
  - regular_7_0
  - regular_10_0
  - regular_7_3
  - flatfaced_p7_q0
  - blended_p7_q0_b25
  - blended_p7_q0_b40
  - blended_p7_q0_b50
  relaxation_paths:
    networks:
    - regular_7_0
    paths:
    - dl_c: 1.0e-07
      minimizer: sd
    - dl_c: 1.0e-07
      minimizer: cg
    - dl_c: 1.0e-05
      minimizer: sd
    - dl_c: 1.0e-07
      minimizer: sd
      stop: net_force
spectra:
  breathing_scene: breathing
  fraction: 0.01
  fractions:
  - 0.01
  - 0.05
  - 0.1
  main_scene: spectra
  table_scene: spectra_table
  windows:
  - 1000
  - 2000
  - 5000
speeds:
  scene: speeds
speeds_gaussian:
  scene: speeds_gaussian
stability:
  energy_budget: 0.0001
  large_p: 32
stress_free_search:
  cpu_budget_s: 300.0
  max_seeds: 24
stress_free_study:
  cpu_budget_s: 120.0
  method_sizes:
  - 100
  - 200
  - 400
  methods:
    continuation: {}
    continuation_stars: {}
    defect_selected:
      pool: 24
    long_anneal:
      anneal_T: 0.03
      anneal_steps: 20000
      starts: 24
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
  sizes:
  - 50
  - 100
  - 200
  - 400
  - 800
work_precision:
  dt:
  - 0.0025
  - 0.005
  - 0.01
  - 0.02
  - 0.04
  - 0.08
  - 0.16
  duration: 20.0
  gamma:
  - 1.0e-06
  - 0.01
  - 0.2
  networks:
  - regular_7_0
  - regular_10_0
  - amorphous_n492_s1
  - amorphous_n1002_s1
  paper_dt_scene: energy_paper_dt
  thermo_every: 0.02
