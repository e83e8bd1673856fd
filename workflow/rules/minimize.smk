# Stage 2: relax a network to its lowest-energy shape with LAMMPS (lammps_inputs/in.minimize).


rule minimize:
    input:
        unpack(stage_inputs("minimize")),
    output:
        **stage_outputs("minimize"),
    params:
        stage="minimize",
        job=job_params("minimize"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/minimize/{network}.log",
    benchmark:
        layout.BENCHMARKS["minimize"]
    script:
        "../scripts/job.py"


rule stress_free_method:
    output:
        **stage_outputs("method"),
    params:
        stage="method",
        job=job_params("method"),
        lammps=LAMMPS_PARAMS,
    wildcard_constraints:
        method="[a-z_]+",
        size="[0-9]+",
    log:
        "logs/stress_free_method/{method}_n{size}.log",
    benchmark:
        layout.BENCHMARKS["stress_free_method"]
    script:
        "../scripts/job.py"


rule relax_path:
    input:
        unpack(stage_inputs("relax_path")),
    output:
        **stage_outputs("relax_path"),
    params:
        stage="relax_path",
        job=job_params("relax_path"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/relax_path/{network}/{path}.log",
    benchmark:
        layout.BENCHMARKS["relax_path"]
    script:
        "../scripts/job.py"
