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

# Product 'shapes' (paper Fig. 1).
shapes:
  networks: [amorphous_V100, regular_7_0, regular_10_0, regular_7_3]

# Fraction of amorphous networks that relax stress-free, against V and the number of
# seven-fold vertices (product 'stress_free_study').
stress_free_study:
  sizes: [50, 100, 200, 400]
  seeds: [1, 2, 3, 4, 5, 6]

# Dynamics scenes (issue: disturbed dynamics). Each (scene, network, disturbance value) is
# one LAMMPS job integrating `replicas` non-interacting copies in one run. Observables
# are output cadences in tau0; anything not listed is not computed, stored or dumped.
scenes:
  energy_ratio:
    networks: [regular_7_3, amorphous_V1000]
    disturbance: {kind: uniform, gamma: [0.01, 0.1, 0.2]}
    replicas: 4
    seed: 1
    duration: 500.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    observables: {energies: 0.1}
  strain_law:               # extra Gamma values for the bond-strain law
    networks: [regular_7_3, amorphous_V1000]
    disturbance: {kind: uniform, gamma: [0.003, 0.03, 0.05, 0.15]}
    replicas: 2
    seed: 2
    duration: 200.0
    dt: 0.01
    energy_tolerance: 1.0e-4
    observables: {energies: 0.1}

# Hessian normal modes of relaxed networks: soft modes are those with omega^2 below each
# threshold (k0/m).
modes:
  soft_thresholds: [1.0e-6, 1.0e-4]

# Product 'energy_ratio' (paper Fig. 4 and the bond-strain law).
energy_ratio:
  series_scene: energy_ratio
  strain_scenes: [energy_ratio, strain_law]
  late_time: 50.0
  blocks: 10
