# Stage 2: relax a network to its lowest-energy shape with LAMMPS (lammps_inputs/in.minimize).


rule minimize:
    input:
        mesh=f"{layout.MESH}/mesh.npz",
        topology=f"{layout.MESH}/topology.json",
    output:
        data=f"{layout.RELAXED}/minimized.data",
        info=f"{layout.RELAXED}/relax.json",
    params:
        spec=lambda w: network_spec(w.network),
        relaxation=section("relaxation", config),
        workdir=layout.workdir(layout.RELAX_WORKDIR),
        identity=job_identity("minimize"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/minimize/{network}.log",
    benchmark:
        layout.BENCHMARKS["minimize"]
    script:
        "../scripts/minimize.py"


rule stress_free_method:
    output:
        json=layout.METHOD,
    params:
        study=section("stress_free_study", config),
        relaxation=section("relaxation", config),
        workdir=layout.workdir(layout.METHOD_WORKDIR),
        identity=job_identity("method"),
        lammps=LAMMPS_PARAMS,
    wildcard_constraints:
        method="[a-z_]+",
        size="[0-9]+",
    log:
        "logs/stress_free_method/{method}_n{size}.log",
    benchmark:
        layout.BENCHMARKS["stress_free_method"]
    script:
        "../scripts/stress_free_method.py"


rule relax_path:
    input:
        mesh=f"{layout.MESH}/mesh.npz",
        topology=f"{layout.MESH}/topology.json",
    output:
        json=layout.RELAX_PATH,
    params:
        path=lambda w: relax_path_spec(w.path),
        thresholds=section("modes", config)["soft_thresholds"],
        workdir=layout.workdir(layout.RELAX_PATH_WORKDIR),
        identity=job_identity("relax_path"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/relax_path/{network}/{path}.log",
    benchmark:
        layout.BENCHMARKS["relax_path"]
    script:
        "../scripts/relax_path.py"
