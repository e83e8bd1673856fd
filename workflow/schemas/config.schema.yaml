$schema: "https://json-schema.org/draft/2020-12/schema"
description: springflow workflow configuration
type: object
additionalProperties: false
required: [networks, relaxation, shapes]
properties:
  lammps:
    description: "how LAMMPS is run: its executable, MPI ranks, timeouts and progress lines"
    type: object
    additionalProperties: false
    properties:
      executable:
        type: [string, "null"]
        description: LAMMPS binary; null uses the lmp of the installed lammps wheel
        default: null
      nprocs:
        description: "MPI ranks of each NVE LAMMPS run (1: serial, bitwise reproducible)"
        type: integer
        minimum: 1
        maximum: 1024
        default: 1
      timeout_factor:
        type: number
        minimum: 1
        default: 10.0
        description: a LAMMPS run is killed after this many times its predicted time
      timeout_floor_s:
        type: number
        exclusiveMinimum: 0
        default: 600.0
        description: the shortest timeout of any LAMMPS run, s (start-up, busy machines)
      progress_s:
        type: number
        exclusiveMinimum: 0
        default: 10.0
        description: an NVE job writes a progress line to its log this often, s
  networks:
    type: object
    description: named networks; a name is referenced by products and scenes
    minProperties: 1
    propertyNames:
      pattern: "^[A-Za-z0-9][A-Za-z0-9_.-]*$"
    additionalProperties:
      type: object
      required: [kind]
      properties:
        kind: {enum: [regular, flatfaced, blended, amorphous, stressfree], description: "network kind: regular (Caspar-Klug p, q), flatfaced, blended, amorphous (n, seed) or stressfree (n)"}
      allOf:
        - if: {properties: {kind: {const: regular}}}
          then:
            required: [p, q]
            additionalProperties: false
            properties:
              kind: {const: regular}
              p: {type: integer, minimum: 1, description: Caspar-Klug index p >= 1}
              q: {type: integer, minimum: 0, description: Caspar-Klug index q >= 0}
        - if: {properties: {kind: {const: flatfaced}}}
          then:
            required: [p, q]
            additionalProperties: false
            properties:
              kind: {const: flatfaced}
              p: {type: integer, minimum: 1, description: Caspar-Klug index p >= 1}
              q:
                type: integer
                minimum: 0
                description: >-
                  Caspar-Klug index q >= 0; the points stay on the icosahedron's flat faces
                  (q = 0: every spring at rest length, a zero-energy polyhedron)
        - if: {properties: {kind: {const: blended}}}
          then:
            required: [p, q, b]
            additionalProperties: false
            properties:
              kind: {const: blended}
              p: {type: integer, minimum: 1, description: Caspar-Klug index p >= 1}
              q: {type: integer, minimum: 0, description: Caspar-Klug index q >= 0}
              b:
                type: integer
                minimum: 0
                maximum: 100
                description: >-
                  percent of the way from the flat faces (0) to the sphere (100): the
                  relaxation's start between the two shapes
        - if: {properties: {kind: {const: amorphous}}}
          then:
            required: [n, seed]
            additionalProperties: false
            properties:
              kind: {const: amorphous}
              n: {type: integer, minimum: 4, description: number of particles}
              seed: {type: integer, minimum: 0, description: "seed of the amorphous network's random points (one network per n and seed)"}
        - if: {properties: {kind: {const: stressfree}}}
          then:
            required: [n]
            additionalProperties: false
            properties:
              kind: {const: stressfree}
              n:
                type: integer
                minimum: 4
                description: >-
                  particles of an amorphous network that relaxes stress-free, found by a
                  seed search (stress_free_search)
  stress_free_search:
    type: object
    additionalProperties: false
    description: the seed search behind every network of kind stressfree
    properties:
      max_seeds: {type: integer, minimum: 1, default: 24, description: seeds 1..max_seeds}
      cpu_budget_s:
        type: number
        exclusiveMinimum: 0
        default: 300.0
        description: CPU seconds the search may spend per network
  relaxation:
    description: "how every network is relaxed to its lowest-energy shape (LAMMPS minimize)"
    type: object
    additionalProperties: false
    properties:
      dl_c:
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 1.0e-10
        description: target max|l - l0| in l0 (the paper uses 1e-5, 1e-7, 1e-10)
      minimizer: {enum: [sd, cg, fire, quickmin, hftn], default: cg, description: "LAMMPS min_style of the relaxation"}
      polish: {enum: [sd, cg, fire, quickmin, hftn, null], default: fire, description: "min_style that continues a run that stalled above dl_c (null: none)"}
      maxiter: {type: integer, minimum: 1, default: 100000, description: "largest number of minimizer iterations of one attempt"}
      starts: {type: integer, minimum: 0, default: 0, description: "extra attempts from compressed, jittered, annealed starts (0: the built positions only); the attempt with the smallest max|l - l0| is kept"}
      compressions:
        description: "radial scale factors of the extra attempts' starts"
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1.5}
        default: [0.95, 0.9, 0.85]
      jitter: {type: number, minimum: 0, default: 0.05, description: "standard deviation of the random displacement of each extra start, l0"}
      anneal_steps: {type: integer, minimum: 0, default: 0, description: "cooled Langevin steps before minimizing an extra attempt (0: no annealing)"}
      anneal_T: {type: number, exclusiveMinimum: 0, default: 1.0e-2, description: "initial annealing temperature, k0 l0^2"}
      seed: {type: integer, minimum: 1, maximum: 899999999, default: 1, description: "seeds the jitter and the annealing of the extra attempts"}
      restart_above:
        type: number
        exclusiveMinimum: 0
        default: 1.0e-9
        description: extra starts run only while the best max|l - l0| exceeds this (l0)
      multistart_max_V:
        type: [integer, "null"]
        minimum: 4
        default: null
        description: no extra starts for networks with more particles (absent = no cap)
      force_free_below:
        type: number
        exclusiveMinimum: 0
        description: >-
          k0 l0; each minimization also stops once the largest net force max|F_i|/k0 is
          below this, so a network that cannot reach dl_c stops force-free instead of at
          maxiter (absent: off; no default, so that a config without it keeps its jobs'
          identities)
      force_free_kinds:
        description: >-
          the network kinds force_free_below applies to (absent: every kind); a network
          outside them is relaxed, and identified, as without the stop
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [regular, flatfaced, blended, amorphous, stressfree]}
      force_free_min_V:
        type: integer
        minimum: 4
        description: >-
          force_free_below applies only to networks of at least this many particles
          (absent: every size)
      accept_unconverged:
        type: boolean
        default: false
        description: >-
          true: a network that misses dl_c is reported with what it reached;
          false: the minimization job fails with the value reached
  shapes:
    description: "the shapes product (paper Fig. 1): which networks are drawn and measured"
    type: object
    additionalProperties: false
    required: [networks]
    properties:
      networks:
        description: "names of the networks the shapes product relaxes, measures and draws"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
      relaxation_paths:
        type: object
        additionalProperties: false
        description: >-
          relax these networks along each path (one minimizer, no polish, no multi-start)
          and compare what each reaches (shapes.json relaxation_paths)
        properties:
          networks: {type: array, uniqueItems: true, items: {type: string}, description: "networks relaxed along each path"}
          paths:
            description: "relaxation paths: a minimizer, its dl_c, stop criterion and iteration cap"
            type: array
            items:
              type: object
              additionalProperties: false
              required: [minimizer, dl_c]
              properties:
                minimizer: {enum: [sd, cg, fire, quickmin, hftn], description: "LAMMPS min_style of the path"}
                dl_c: {type: number, exclusiveMinimum: 0, description: "the path's stop threshold, l0 (or k0 l0 for stop: net_force)"}
                stop:
                  enum: [spring_deformation, net_force]
                  description: >-
                    stop when the largest spring deformation (default) or the largest net
                    force on a particle over k0 is below dl_c
                maxiter: {type: integer, minimum: 1, description: "iteration cap of the path (default: relaxation.maxiter)"}
  stress_free_study:
    description: "the fraction of amorphous networks that relax stress-free, against V (paper Sec. III A)"
    type: object
    additionalProperties: false
    properties:
      sizes:
        description: "particle numbers V of the study's amorphous networks"
        type: array
        uniqueItems: true
        items: {type: integer, minimum: 4}
      seeds:
        description: "seeds of the study's amorphous networks (one network per size and seed)"
        type: array
        uniqueItems: true
        items: {type: integer, minimum: 0}
      methods:
        type: object
        default: {}
        description: >-
          other ways of finding stress-free networks, each run on method_sizes within
          cpu_budget_s per (method, V): long_anneal, deep_compression (relaxation
          strategy fields), defect_selected (pool = seeds built to choose from),
          continuation and continuation_stars (rest-length continuation, no options)
        propertyNames: {enum: [long_anneal, deep_compression, defect_selected, continuation,
                               continuation_stars]}
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            starts: {type: integer, minimum: 0, description: "extra relaxation attempts of the method (relaxation.starts)"}
            anneal_steps: {type: integer, minimum: 0, description: "cooled Langevin steps of each attempt (relaxation.anneal_steps)"}
            anneal_T: {type: number, exclusiveMinimum: 0, description: "initial annealing temperature, k0 l0^2 (relaxation.anneal_T)"}
            compressions:
              description: "radial scale factors of the attempts' starts (relaxation.compressions)"
              type: array
              minItems: 1
              items: {type: number, exclusiveMinimum: 0, maximum: 1.5}
            jitter: {type: number, minimum: 0, description: "random displacement of each start, l0 (relaxation.jitter)"}
            pool: {type: integer, minimum: 1, description: "defect_selected: seeds built to choose the network from"}
      method_sizes:
        description: "the V at which each method runs"
        type: array
        uniqueItems: true
        items: {type: integer, minimum: 4}
        default: []
      cpu_budget_s:
        type: number
        exclusiveMinimum: 0
        default: 60.0
        description: CPU seconds per (method, V)
  scenes:
    type: object
    description: dynamics scenes; each runs its networks under its disturbances
    propertyNames:
      pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"
    additionalProperties:
      type: object
      additionalProperties: false
      required: [networks, disturbance, replicas, duration, energy_tolerance, observables]
      properties:
        networks:
          description: "names of the networks the scene runs (one job per network and case)"
          type: array
          minItems: 1
          uniqueItems: true
          items: {type: string}
        disturbance:
          description: "the start: uniform (Gamma values), gaussian (mu, sigma_over_mu) or breathing (radial amplitudes); one case per value"
          type: object
          required: [kind]
          properties:
            kind: {enum: [uniform, gaussian, breathing], description: "uniform: v = Gamma v0 xi, xi uniform in [-1, 1] (Gamma dimensionless); gaussian: isotropic Gaussian speeds; breathing: a uniform radial displacement"}
          allOf:
            - if: {properties: {kind: {const: uniform}}}
              then:
                additionalProperties: false
                required: [gamma]
                properties:
                  kind: {const: uniform}
                  gamma:
                    description: "disturbance strengths Gamma (dimensionless; v = Gamma v0 xi), one case each"
                    type: array
                    minItems: 1
                    uniqueItems: true
                    items: {type: number, exclusiveMinimum: 0}
            - if: {properties: {kind: {const: gaussian}}}
              then:
                additionalProperties: false
                required: [mu, sigma_over_mu]
                properties:
                  kind: {const: gaussian}
                  mu:
                    description: "mean speeds mu of the Gaussian starts, v0, one case each"
                    type: array
                    minItems: 1
                    uniqueItems: true
                    items: {type: number, exclusiveMinimum: 0}
                  sigma_over_mu:
                    description: "widths sigma/mu of the Gaussian speed distribution, one case each"
                    type: array
                    minItems: 1
                    uniqueItems: true
                    items: {type: number, minimum: 0}
            - if: {properties: {kind: {const: breathing}}}
              then:
                additionalProperties: false
                required: [amplitude]
                properties:
                  kind: {const: breathing}
                  amplitude:
                    description: "radial displacement amplitudes of the breathing start, l0, one case each"
                    type: array
                    minItems: 1
                    uniqueItems: true
                    items: {type: number, exclusiveMinimum: 0}
        replicas: {type: integer, minimum: 1, maximum: 10000, description: "independent replicas of each case, run together in one LAMMPS job"}
        seed: {type: integer, minimum: 0, default: 1, description: "seed of the replicas' disturbances (each case derives its own from it)"}
        duration: {type: number, exclusiveMinimum: 0, description: simulated time, tau0}
        dt:
          type: number
          exclusiveMinimum: 0
          description: timestep, tau0; omitted, it is chosen from energy_tolerance
        energy_tolerance:
          type: number
          exclusiveMinimum: 0
          description: a run whose max|E(t) - E0|/(E0 - E_min) exceeds this fails
        remove_momentum:
          description: >-
            momentum removal of each start: none (the paper's protocol), linear (the
            centre-of-mass velocity), linear+angular (and the rigid rotation); true means
            linear+angular, false none
          oneOf:
            - {type: boolean}
            - {type: string, enum: [none, linear, "linear+angular"]}
          default: false
        residual_fraction:
          type: number
          exclusiveMinimum: 0
          default: 1.0e-3
          description: >-
            refuse a job whose relaxed network would still release more than this
            fraction of the disturbance energy in a further minimization (an unfinished
            relaxation); the stored energy of a force-free strained minimum is not counted
        velocity_log_per_decade: {type: integer, minimum: 0, default: 0, description: "velocities or speeds written log-spaced in time, this many frames per decade (0: at the observable's cadence)"}
        halt_below:
          type: number
          exclusiveMinimum: 0
          exclusiveMaximum: 1
          description: stop once every replica's R_g^2/R^2 is below this (crumpled)
        retire_every:
          type: number
          minimum: 0
          default: 10.0
          description: >-
            with halt_below: every this many tau0 (rounded up to the rg cadence), each
            replica already below halt_below stops costing (its bonds deleted, its atoms out
            of the integrator; lammps_inputs/in.retire); its series end there. 0: no
            retirement (every replica runs until the last has collapsed)
        sequential:
          type: object
          additionalProperties: false
          required: [batch, precision]
          description: >-
            replicas in batches of the fixed design's (the same seeds, a prefix of its
            replicas), another batch only while the case is undecided: the exact 95%
            interval of its collapsed fraction straddles one half, or more than half
            collapsed and the mean collapse time to halt_below is known to worse than
            precision (springflow.analysis.sequential); replicas is then the most it runs.
            Needs halt_below and the rg observable (frames allowed, no other)
          properties:
            batch: {type: integer, minimum: 1, description: "replicas per batch"}
            precision:
              type: number
              exclusiveMinimum: 0
              description: largest relative standard error of the mean collapse time
        thermo_every:
          type: number
          exclusiveMinimum: 0
          description: >-
            cadence of the thermo rows (total energy, progress), tau0; default 100 rows a
            run
        observables:
          type: object
          additionalProperties: false
          description: output cadence of each observable the scene needs, tau0
          properties:
            energies: {type: number, exclusiveMinimum: 0, description: "cadence of E_K and E_P per replica, tau0"}
            rg: {type: number, exclusiveMinimum: 0, description: "cadence of each replica's radius of gyration, tau0"}
            velocities: {type: number, exclusiveMinimum: 0, description: "cadence of the velocity dump, tau0"}
            frames: {type: number, exclusiveMinimum: 0, description: "cadence of the position dump, tau0"}
            speeds:
              type: number
              exclusiveMinimum: 0
              description: >-
                speed histograms made inside LAMMPS (64 bins), no dump; log-spaced with
                velocity_log_per_decade
  limits:
    type: object
    additionalProperties: false
    description: >-
      what a job may cost, estimated before any job runs; a config over a limit is refused
      with the estimate and the key that raises it (defaults fit a 2-core, 24 GB machine)
    properties:
      max_particles:
        {type: integer, minimum: 4, default: 2000000, description: particles of one network}
      max_job_memory_mb:
        {type: integer, minimum: 100, default: 20000, description: estimated memory of one job}
      max_job_hours:
        {type: number, exclusiveMinimum: 0, default: 48.0, description: estimated LAMMPS time of one job}
      max_output_gb:
        {type: number, exclusiveMinimum: 0, default: 5.0, description: estimated output of one job}
      max_nve_jobs:
        type: integer
        minimum: 1
        default: 5000
        description: >-
          NVE jobs of all scenes together (networks x cases); Snakemake plans every job
          before it runs any, which takes minutes past a few thousand
      max_energy_per_particle:
        type: number
        exclusiveMinimum: 0
        default: 1.0e+6
        description: >-
          largest kinetic energy per particle (k0 l0^2) a disturbance may give at the start,
          bounded from the disturbance values alone; far above it the springs' energies
          overflow LAMMPS's thermo output
  integrator:
    description: "the velocity-Verlet error model behind every timestep choice"
    type: object
    additionalProperties: false
    properties:
      error_coefficient:
        type: number
        exclusiveMinimum: 0
        default: 0.08
        description: c in max|dE|/E = c (omega_max dt)^2, measured by work_precision
  modes:
    description: "the Hessian of each relaxed network (modes.json)"
    type: object
    additionalProperties: false
    properties:
      soft_thresholds:
        description: "omega^2 thresholds (k0/m) below which vibrational modes are counted soft"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
        default: [1.0e-6, 1.0e-4]
      quartic_below:
        type: number
        exclusiveMinimum: 0
        default: 1.0e-3
        description: >-
          vibrational modes with omega^2 below this get a quartic coefficient and a
          crossover Gamma (energy_ratio's explanation)
  energy_ratio:
    description: "the E_K/E_P product (paper Fig. 4): its scenes and averaging"
    type: object
    additionalProperties: false
    required: [series_scene, strain_scenes]
    properties:
      series_scene: {type: string, description: scene of the E_K/E_P(t) panels}
      strain_scenes:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
        description: scenes whose runs make the bond-strain law
      series_scenes:
        type: array
        uniqueItems: true
        items: {type: string}
        default: []
        description: more scenes of the late ratio (the Gamma scan; e.g. momentum removed)
      window_scene:
        type: ["string", "null"]
        default: null
        description: scene of long runs whose late ratio is measured over each window
      windows:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
        default: [100.0, 300.0, 1000.0, 3000.0]
        description: averaging windows from late_time, tau0
      late_time: {type: number, minimum: 0, default: 50.0, description: "late averages start here, tau0"}
      blocks: {type: integer, minimum: 2, default: 10, description: "blocks of the late window behind each block-average error"}
  spectra:
    description: "the kinetic-energy spectra product (paper Fig. 2): its scenes and the omega_M rule"
    type: object
    additionalProperties: false
    required: [main_scene, table_scene, breathing_scene]
    properties:
      main_scene: {type: string, description: "scene of the E_K(t) series and spectra of the main panels"}
      table_scene: {type: string, description: "scene of the period of omega_M over networks and Gamma"}
      breathing_scene: {type: string, description: "scene of the breathing-mode runs (omega_g)"}
      fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.01, description: "omega_M is the highest frequency whose amplitude exceeds this fraction of the largest peak's"}
      fractions:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        default: [0.01, 0.05, 0.1]
        description: amplitude cuts of the omega_M rule, one reading each (omega_M_by_cut)
      windows:
        description: "spectrum windows [0, W], tau0; omega_M is reported for the largest"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
        default: [1000, 2000, 5000]
  crumpling:
    description: "the crumpling product (paper Fig. 3): collapse times and Gamma_c"
    type: object
    additionalProperties: false
    required: [scenes, threshold, series_network]
    properties:
      scenes:
        description: "scenes whose runs give collapse times (each with rg and halt_below)"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
      threshold: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "a replica has collapsed once R_g^2/R^2 is below this"}
      series_network: {type: string, description: "network of the R_g^2/R^2(t) panel and the dt check"}
      snapshot_gamma:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: Gamma of the run whose first and last frames are drawn (null - none)
      thresholds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        default: [0.75, 0.5, 0.25]
        description: readings of tau_c, the first time R_g^2/R^2 < each
      plateau:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.9
        description: onset of the collapse (onset_to_end reading) - the last time above this
      min_replicas_interval:
        type: integer
        minimum: 2
        default: 20
        description: Gamma_c gets a bootstrap interval only with this many replicas per Gamma
      bootstrap: {type: integer, minimum: 10, default: 500, description: "bootstrap resamples behind the Gamma_c intervals"}
      ratio_bootstrap:
        type: integer
        minimum: 200
        default: 20000
        description: >-
          bootstrap resamples behind the Gamma_c ratio's and the critical strains' intervals,
          which the report judges at their Monte Carlo extent (vectorised: about 1 s for
          20,000 over the paper's 16 networks); at least 200, so that both ends of a 95%
          percentile interval get finite bounds
      dt_check:
        type: [object, "null"]
        additionalProperties: false
        required: [scene]
        default: null
        description: >-
          a scene of the series network at a larger dt (same Gammas, window and seeds as the
          crumpling scenes): its mean collapse times against theirs (null - no check)
        properties:
          scene: {type: string, description: "the scene at the larger dt"}
          margin:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
            description: equivalence margin (default springflow.defaults.DT_CHECK_MARGIN, 0.1)
  speeds:
    description: "the speed-distribution product (paper Fig. 5)"
    type: object
    additionalProperties: false
    required: [scene]
    properties:
      scene: {type: string, description: "scene of uniform starts whose speeds are measured (observable speeds or velocities)"}
  speeds_gaussian:
    description: "the Gaussian-start speed product (paper Fig. 6)"
    type: object
    additionalProperties: false
    required: [scene]
    properties:
      scene: {type: string, description: "scene of gaussian starts whose speeds are measured"}
  work_precision:
    description: "the energy error against dt and run time (a user request)"
    type: object
    additionalProperties: false
    required: [networks, gamma, dt, duration]
    properties:
      networks: {type: array, minItems: 1, uniqueItems: true, items: {type: string}, description: "networks of the sweep"}
      gamma:
        description: "Gamma values of the sweep (dimensionless)"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      dt:
        description: "timesteps of the sweep, tau0 (at least two, for the dt^2 slope)"
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      duration: {type: number, exclusiveMinimum: 0, description: "simulated time of each run, tau0"}
      thermo_every: {type: number, exclusiveMinimum: 0, default: 0.02, description: "cadence of the energy rows the error is measured on, tau0"}
      paper_dt_scene:
        type: ["string", "null"]
        default: null
        description: >-
          a scene run at the paper's dt = 1e-4 whose measured energy error the product
          reports directly (energy_conservation claim)
  stability:
    description: "the stiff and extreme cases (a user request)"
    type: object
    additionalProperties: false
    properties:
      energy_budget: {type: number, exclusiveMinimum: 0, default: 1.0e-4, description: "energy tolerance the cases' dt is chosen for"}
      large_p: {type: integer, minimum: 1, default: 32, description: "p of the large (p, 0) network of the experiment"}
