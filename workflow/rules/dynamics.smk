# Stage 3: disturbed NVE dynamics of relaxed networks, one LAMMPS job per
# (scene, network, disturbance case), replicas integrated together in that job;
# normal modes of relaxed networks for the products that compare with them.


# On SLURM, a job that starts its own MPI ranks (srun inside the allocation) carries the
# `mpi` resource, so that the executor does not wrap the job itself in a one-task srun.
NVE_MPI = {"mpi": "srun"} if LAMMPS["nprocs"] > 1 else {}


wildcard_constraints:
    scene="|".join(map(re.escape, config.get("scenes", {}) or ["__none__"])),


rule nve:
    # only the configured cases: a target of another (results/ratio/r20/gamma1e-320/...)
    # is "no rule to produce it", not an error inside an input function
    wildcard_constraints:
        case="|".join(sorted({re.escape(c) for sc in (config.get("scenes") or {}).values()
                              for c in scene_cases(sc)}) or ["__none__"]),
    input:
        unpack(nve_inputs),
    output:
        run=layout.RUN,
    params:
        scene=lambda w: job_params(config["scenes"][w.scene], w.case),
        spec=lambda w: network_spec(w.network),
        workdir=layout.workdir(layout.NVE_WORKDIR),
        identity=job_identity("nve"),
        lammps=LAMMPS_PARAMS,
        error_coefficient=ERROR_COEFFICIENT,
    resources:
        tasks=LAMMPS["nprocs"],
        mem_mb=lambda w: costs.nve_memory_mb(networks.size(network_spec(w.network)),
                                             config["scenes"][w.scene]["replicas"]),
        runtime=nve_minutes,
        **NVE_MPI,
    log:
        "logs/nve/{scene}/{network}/{case}.log",
    benchmark:
        layout.BENCHMARKS["nve"]
    script:
        "../scripts/nve.py"


rule modes:
    input:
        mesh=f"{layout.MESH}/mesh.npz",
        topology=f"{layout.MESH}/topology.json",
        data=f"{layout.RELAXED}/minimized.data",
        relax=f"{layout.RELAXED}/relax.json",
    output:
        json=layout.MODES,
    params:
        thresholds=section("modes", config)["soft_thresholds"],
        quartic_below=section("modes", config)["quartic_below"],
        identity=job_identity("modes"),
    log:
        "logs/modes/{network}.log",
    benchmark:
        layout.BENCHMARKS["modes"]
    script:
        "../scripts/modes.py"
