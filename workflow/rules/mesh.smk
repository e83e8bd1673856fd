# Stage 1: build a network (any kind of springflow.networks) and write its LAMMPS data file
# (a stressfree network: from the seed its stress_free_search checkpoint found; the build
# waits for the search, whose result - the seed - decides the network);
# plan: its omega_max as built, for scenes that choose dt from their energy budget.


checkpoint stress_free_search:
    output:
        **stage_outputs("search"),
    params:
        stage="search",
        job=job_params("search"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/stress_free_search/{network}.log",
    benchmark:
        layout.BENCHMARKS["stress_free_search"]
    script:
        "../scripts/job.py"


rule build_mesh:
    input:
        # the search's output through its checkpoint (registry: the same file)
        unpack(reads(lambda w: {"search": search_input(w.network)})),
    output:
        **stage_outputs("build"),
    params:
        stage="build",
        job=job_params("build"),
    group: build_group
    log:
        "logs/build_mesh/{network}.log",
    benchmark:
        layout.BENCHMARKS["build_mesh"]
    script:
        "../scripts/job.py"


rule plan:
    input:
        unpack(stage_inputs("plan")),
    output:
        **stage_outputs("plan"),
    params:
        stage="plan",
        job=job_params("plan"),
    group: build_group
    log:
        "logs/plan/{network}.log",
    benchmark:
        layout.BENCHMARKS["plan"]
    script:
        "../scripts/job.py"
