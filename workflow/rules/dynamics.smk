# Stage 3: disturbed NVE dynamics of relaxed networks, one LAMMPS job per
# (scene, network, disturbance case), replicas integrated together in that job; one rule
# per scene (nve_<scene>), whose outputs are every file its observables write;
# normal modes of relaxed networks for the products that compare with them.


# On SLURM, a job that starts its own MPI ranks (srun inside the allocation) carries the
# `mpi` resource, so that the executor does not wrap the job itself in a one-task srun.
NVE_MPI = {"mpi": "srun"} if LAMMPS["nprocs"] > 1 else {}


wildcard_constraints:
    scene="|".join(map(re.escape, config.get("scenes", {}) or ["__none__"])),


for _scene, _sc in (config.get("scenes") or {}).items():

    rule:
        name:
            f"nve_{_scene}"
        # only the scene's configured cases: a target of another
        # (results/ratio/r20/gamma1e-320/...) is "no rule to produce it", not an error
        # inside an input function
        wildcard_constraints:
            scene=re.escape(_scene),
            case="|".join(sorted(re.escape(c) for c in scene_cases(_sc)) or ["__none__"]),
        input:
            unpack(stage_inputs("nve")),
        output:
            **stage_outputs("nve", _scene),
        params:
            stage="nve",
            job=job_params("nve"),
            lammps=LAMMPS_PARAMS,
        resources:
            tasks=LAMMPS["nprocs"],
            mem_mb=lambda w: costs.nve_memory_mb(networks.size(network_spec(w.network)),
                                                 config["scenes"][w.scene]["replicas"]),
            runtime=nve_minutes,
            **NVE_MPI,
        # the scenes of the longest jobs first; on a cluster, a scene of small jobs shares
        # group jobs
        priority: scene_priority(_scene)
        group: scene_group(_scene)
        log:
            "logs/nve/{scene}/{network}/{case}.log",
        benchmark:
            layout.BENCHMARKS["nve"]
        script:
            "../scripts/job.py"


rule modes:
    input:
        unpack(stage_inputs("modes")),
    output:
        **stage_outputs("modes"),
    params:
        stage="modes",
        job=job_params("modes"),
    log:
        "logs/modes/{network}.log",
    benchmark:
        layout.BENCHMARKS["modes"]
    script:
        "../scripts/job.py"
