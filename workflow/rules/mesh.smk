# Stage 1: build a network (any kind of springflow.networks) and write its LAMMPS data file
# (a stressfree network: from the seed its stress_free_search checkpoint found; the build
# waits for the search, whose result - the seed - decides the network);
# plan: its omega_max as built, for scenes that choose dt from their energy budget.


checkpoint stress_free_search:
    output:
        json=layout.SEARCH,
        manifest=manifest(layout.SEARCH),
    params:
        stage="search",
        job=job_params("search"),
        workdir=layout.workdir(layout.SEARCH_WORKDIR),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/stress_free_search/{network}.log",
    benchmark:
        layout.BENCHMARKS["stress_free_search"]
    script:
        "../scripts/job.py"


rule build_mesh:
    input:
        search=lambda w: search_input(w.network),
    output:
        data=f"{layout.MESH}/network.data",
        mesh=f"{layout.MESH}/mesh.npz",
        info=f"{layout.MESH}/topology.json",
        manifest=manifest(f"{layout.MESH}/topology.json"),
    params:
        stage="build",
        job=job_params("build"),
    log:
        "logs/build_mesh/{network}.log",
    benchmark:
        layout.BENCHMARKS["build_mesh"]
    script:
        "../scripts/job.py"


rule plan:
    input:
        mesh=f"{layout.MESH}/mesh.npz",
        topology=f"{layout.MESH}/topology.json",
    output:
        json=layout.PLAN,
        manifest=manifest(layout.PLAN),
    params:
        stage="plan",
        job=job_params("plan"),
    log:
        "logs/plan/{network}.log",
    benchmark:
        layout.BENCHMARKS["plan"]
    script:
        "../scripts/job.py"
