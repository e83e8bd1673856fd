# springflow configuration: validated against workflow/schemas/config.schema.yaml
# before any job runs. Lengths in l0, masses in m, times in tau0 = sqrt(m/k0).

lammps:
  executable: null        # null: the lmp of the installed lammps wheel; or a cluster build
  nprocs: 1               # MPI ranks per LAMMPS job

# Named networks. regular: Caspar-Klug (p, q), V = 10T + 2, T = p^2 + pq + q^2.
# amorphous: n random points relaxed on a sphere (Lennard-Jones), Delaunay-bonded.
networks:
  amorphous_V100: {kind: amorphous, n: 100, seed: 1}
  regular_7_0:    {kind: regular, p: 7, q: 0}
  regular_10_0:   {kind: regular, p: 10, q: 0}
  regular_7_3:    {kind: regular, p: 7, q: 3}    # chiral; (3, 7) is its mirror image
  amorphous_V1000: {kind: amorphous, n: 1000, seed: 1}

# Relaxation to the lowest-energy shape (springflow.relax): LAMMPS minimize until
# max|l - l0| < dl_c, polish a stalled run, then (for strained minima) multi-start
# from compressed, jittered, annealed starts.
relaxation:
  dl_c: 1.0e-10
  minimizer: cg           # sd is the paper's method; cg reaches 1e-10 in a few thousand steps
  polish: fire
  maxiter: 100000
  starts: 12
  compressions: [0.95, 0.9, 0.85]
  jitter: 0.05
  anneal_steps: 5000
  anneal_T: 1.0e-2
  seed: 1
  accept_unconverged: true  # strained minima are reported (stress_free: false), not failures
  multistart_max_V: 500     # no multi-start above this V: measured, none of 12 starts improved
                            # on the direct relaxation at V = 1000 or 1002 (130-190 s each)
  force_free_below: 1.0e-13 # stop a minimization once max|F_i|/k0 < 1e-13, only for
  force_free_kinds: [amorphous]  # amorphous networks of V >= 100: measured on all 91 of the
  force_free_min_V: 100     # paper run, the same classification and kept attempt, positions
                            # within 1.4e-10 l0, 631 s to 174 s (benchmarks/RESULTS.md u); not
                            # for soft ones (V = 50, blended, (10,0)), whose shapes still move

# Product 'shapes' (paper Fig. 1).
shapes:
  networks: [amorphous_V100, regular_7_0, regular_10_0, regular_7_3, flatfaced_p7_q0,
             blended_p7_q0_b25, blended_p7_q0_b40, blended_p7_q0_b50]   # (7,0) starts
                            # 25, 40, 50% of the way from the flat faces to the sphere
  relaxation_paths:         # the paper's steepest descent beside cg, at its dl_c
    networks: [regular_7_0]
    paths: [{minimizer: sd, dl_c: 1.0e-7}, {minimizer: cg, dl_c: 1.0e-7},
            {minimizer: sd, dl_c: 1.0e-5},
            {minimizer: sd, dl_c: 1.0e-7, stop: net_force}]   # the paper's stop, read as
                                                              # the largest net force

# Fraction of amorphous networks that relax stress-free, against V and the number of
# seven-fold vertices (product 'stress_free_study').
stress_free_study:
  sizes: [50, 100, 200, 400]
  seeds: [1, 2, 3, 4, 5, 6]
  methods:                  # other ways of finding stress-free networks (stress_free_study.methods)
    long_anneal: {starts: 24, anneal_steps: 20000, anneal_T: 0.03}
    defect_selected: {pool: 24}   # build 24 more seeds, relax the fewest-defect ones first
    continuation: {}        # rest-length continuation from the Delaunay lengths to l0
    continuation_stars: {}  # the same, one seven-fold star at a time
  method_sizes: [200]       # config.paper.yaml runs more sizes with a larger budget
  cpu_budget_s: 30.0        # per (method, V)

# Networks of kind stressfree (e.g. stressfree_n200) are the first seed 1, 2, ... whose
# amorphous network relaxes stress-free with the relaxation above, within this budget.
stress_free_search:
  max_seeds: 24
  cpu_budget_s: 300.0

# Dynamics scenes (issue: disturbed dynamics). Each (scene, network, disturbance value) is
# one LAMMPS job integrating `replicas` non-interacting copies in one run. Observables
# are output cadences in tau0; anything not listed is not computed, stored or dumped.
scenes:
  energy_ratio:             # the paper's protocol: no momentum removed. stressfree_n200 and
                            # amorphous_n200_s1 (a strained minimum) separate prestress
    networks: [regular_7_3, amorphous_V1000, stressfree_n200, amorphous_n200_s1]
    disturbance: {kind: uniform, gamma: [1.0e-5, 1.0e-4, 0.01, 0.1, 0.2]}
    replicas: 4
    seed: 1
    duration: 500.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    observables: {energies: 0.1, rg: 1.0}   # rg: which replicas crumpled
  energy_ratio_nomom:       # the same starts with linear and angular momentum removed
    networks: [regular_7_3, amorphous_V1000, stressfree_n200]
    disturbance: {kind: uniform, gamma: [1.0e-5, 1.0e-4, 0.01, 0.1, 0.2]}
    replicas: 4
    seed: 1
    duration: 500.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    remove_momentum: linear+angular
    observables: {energies: 0.1, rg: 1.0}
  energy_ratio_long:        # windows up to ~5 periods of (7,3)'s slowest modes (T ~ 1900)
    networks: [regular_7_3, stressfree_n200]
    disturbance: {kind: uniform, gamma: [1.0e-4, 0.01]}
    replicas: 2
    seed: 1
    duration: 10000.0
    dt: 0.02
    energy_tolerance: 1.0e-3
    observables: {energies: 0.5}
  strain_law:               # extra Gamma values for the bond-strain law
    networks: [regular_7_3, amorphous_V1000]
    disturbance: {kind: uniform, gamma: [0.003, 0.03, 0.05, 0.15]}
    replicas: 2
    seed: 2
    duration: 200.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    observables: {energies: 0.1, rg: 1.0}

  spectra:                  # paper Fig. 2: E_K(t) of (7,0), windows up to t = 5000
    networks: [regular_7_0]
    disturbance: {kind: uniform, gamma: [1.0e-6, 0.2]}
    replicas: 1
    seed: 3
    duration: 5000.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    observables: {energies: 0.01}   # T_i: maxima need 0.01 or finer
  spectra_table:            # period of omega_M over (7,q), q = 0..7, and amorphous
    networks: [regular_p7_q0, regular_p7_q1, regular_p7_q2, regular_p7_q3, regular_p7_q4,
               regular_p7_q5, regular_p7_q6, regular_p7_q7, amorphous_n492_s1,
               stressfree_n200, amorphous_n200_s1]   # the last two: prestress at one V
    disturbance: {kind: uniform, gamma: [1.0e-6, 0.01, 0.2]}
    replicas: 1
    seed: 4
    duration: 1000.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    observables: {energies: 0.05}
  energy_paper_dt:          # the paper's dt = 1e-4, 1e6 steps: the energy error measured
    networks: [regular_p7_q0]
    disturbance: {kind: uniform, gamma: [0.1]}
    replicas: 1
    seed: 8
    duration: 100.0
    dt: 1.0e-4
    energy_tolerance: 1.0e-6
    thermo_every: 0.01
    observables: {}
  breathing:                # uniform outward radial displacement, zero velocity: an
    networks: [regular_7_0, flatfaced_p7_q0]   # amplitude scan; E_K as well (its spectrum
                                               # peaks at 2 omega); the flat-faced start
    disturbance: {kind: breathing, amplitude: [0.001, 0.01, 0.1]}
    replicas: 1
    duration: 200.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    observables: {rg: 0.05, energies: 0.05}
  crumpling:                # paper Fig. 3(a-c); stops once every replica has crumpled
    networks: [regular_7_0]   # frames: the snapshots of Fig. 3(b)
    disturbance: {kind: uniform, gamma: [0.1, 0.12, 0.13, 0.14, 0.15, 0.16, 0.18]}
    replicas: 4             # the paper uses 60
    seed: 5
    duration: 1500.0
    dt: 0.02
    energy_tolerance: 1.0e-3
    halt_below: 0.25
    observables: {rg: 1.0, frames: 50.0}
  crumpling_dt:             # the crumpling dt check: scene crumpling at twice its dt
    networks: [regular_7_0]
    disturbance: {kind: uniform, gamma: [0.14, 0.16, 0.18]}
    replicas: 4
    seed: 5                 # crumpling's: the same initial velocities, paired replicas
    duration: 1500.0
    dt: 0.04
    energy_tolerance: 1.0e-3
    halt_below: 0.25
    observables: {rg: 1.0}
  crumpling_amorphous:      # paper Fig. 3(c): same runs;
                            # the V = 200 pair separates prestress
    networks: [amorphous_n492_s1, stressfree_n200, amorphous_n200_s1]
    disturbance: {kind: uniform, gamma: [0.06, 0.08, 0.1, 0.12, 0.13, 0.14, 0.15, 0.16, 0.18]}
    replicas: 4
    seed: 5
    duration: 1500.0
    dt: 0.02
    energy_tolerance: 1.0e-3
    halt_below: 0.25
    observables: {rg: 1.0, frames: 50.0}   # frames: bond strain before collapse
  crumpling_family:         # paper Fig. 3(d): (7,q), q = 1..7
    networks: [regular_p7_q1, regular_p7_q2, regular_p7_q3, regular_p7_q4, regular_p7_q5,
               regular_p7_q6, regular_p7_q7]
    disturbance: {kind: uniform, gamma: [0.14, 0.18]}
    replicas: 3
    seed: 5
    duration: 1000.0
    dt: 0.02
    energy_tolerance: 1.0e-3
    halt_below: 0.25
    observables: {rg: 1.0, frames: 50.0}
  speeds:                   # paper Fig. 5: uniform starts (the V = 200 pair: prestress)
    networks: [regular_10_0, amorphous_n1002_s1, stressfree_n200, amorphous_n200_s1]
    disturbance: {kind: uniform, gamma: [0.001, 0.01, 0.1, 0.2]}
    replicas: 4
    seed: 6
    duration: 20.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    velocity_log_per_decade: 10
    observables: {speeds: 0.01}     # histograms inside LAMMPS; {velocities: ...} dumps
  speeds_gaussian:          # paper Fig. 6: isotropic Gaussian-speed starts
    networks: [regular_10_0, amorphous_n1002_s1]
    disturbance: {kind: gaussian, mu: [0.01, 0.1], sigma_over_mu: [0.1, 0.25]}
    replicas: 4
    seed: 7
    duration: 20.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    velocity_log_per_decade: 10
    observables: {speeds: 0.01}     # histograms inside LAMMPS; {velocities: ...} dumps

# Hessian normal modes of relaxed networks: soft modes are those with omega^2 below each
# threshold (k0/m).
modes:
  soft_thresholds: [1.0e-6, 1.0e-4]

# Product 'energy_ratio' (paper Fig. 4 and the bond-strain law).
energy_ratio:
  series_scene: energy_ratio          # E_K/E_P(t) panels
  series_scenes: [energy_ratio, energy_ratio_nomom]   # the Gamma scan, both protocols
  window_scene: energy_ratio_long     # the window scan
  windows: [100, 300, 1000, 3000, 9900]
  strain_scenes: [energy_ratio, strain_law]
  late_time: 50.0
  blocks: 10

# Product 'spectra' (paper Fig. 2 and Sec. III B).
spectra:
  main_scene: spectra
  table_scene: spectra_table
  breathing_scene: breathing
  fraction: 0.01            # omega_M rule: highest peak with >= 1% of the largest amplitude
  fractions: [0.01, 0.05, 0.1]    # every cut, one reading each (omega_M_by_cut)
  windows: [1000, 2000, 5000]

# Product 'crumpling' (paper Fig. 3).
crumpling:
  scenes: [crumpling, crumpling_amorphous, crumpling_family]
  threshold: 0.5            # tau_c (primary reading): first time R_g^2/R^2 < threshold
  thresholds: [0.75, 0.5, 0.25]   # every reading of tau_c (and onset_to_end, from 0.9)
  series_network: regular_7_0
  snapshot_gamma: 0.14
  dt_check: {scene: crumpling_dt, margin: 0.1}   # mean tau_c at dt 0.04 against dt 0.02

# Products 'speeds' and 'speeds_gaussian' (paper Figs. 5 and 6).
speeds:
  scene: speeds
speeds_gaussian:
  scene: speeds_gaussian

# Products 'work_precision' and 'stability' (error against run time; stiff and extreme cases).
integrator:
  error_coefficient: 0.08   # c in max|dE|/E = c (omega_max dt)^2 (work_precision measures it)
work_precision:
  networks: [regular_7_0, regular_10_0, amorphous_n492_s1, amorphous_n1002_s1]
  gamma: [1.0e-6, 0.01, 0.2]
  dt: [0.0025, 0.005, 0.01, 0.02, 0.04, 0.08, 0.16]
  duration: 20.0
  thermo_every: 0.02
  paper_dt_scene: energy_paper_dt   # measured at dt = 1e-4 (the paper's), not extrapolated
stability:
  energy_budget: 1.0e-4
  large_p: 32               # (32,0): V = 10242
