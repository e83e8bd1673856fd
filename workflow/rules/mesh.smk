# Stage 1: build a network (any kind of springflow.networks) and write its LAMMPS data file
# (a stressfree network: from the seed its stress_free_search checkpoint found; the build
# waits for the search, whose result - the seed - decides the network);
# plan: its omega_max as built, for scenes that choose dt from their energy budget.


checkpoint stress_free_search:
    output:
        json=layout.SEARCH,
    params:
        spec=lambda w: network_spec(w.network),
        relaxation=section("relaxation", config),
        search=section("stress_free_search", config),
        identity=job_identity("search"),
        workdir=layout.workdir(layout.SEARCH_WORKDIR),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/stress_free_search/{network}.log",
    benchmark:
        layout.BENCHMARKS["stress_free_search"]
    script:
        "../scripts/stress_free_search.py"


rule build_mesh:
    input:
        search=lambda w: search_input(w.network),
    output:
        data=f"{layout.MESH}/network.data",
        mesh=f"{layout.MESH}/mesh.npz",
        info=f"{layout.MESH}/topology.json",
    params:
        spec=lambda w: network_spec(w.network),
        identity=job_identity("build"),
    log:
        "logs/build_mesh/{network}.log",
    benchmark:
        layout.BENCHMARKS["build_mesh"]
    script:
        "../scripts/build_mesh.py"


rule plan:
    input:
        mesh=f"{layout.MESH}/mesh.npz",
        topology=f"{layout.MESH}/topology.json",
    output:
        json=layout.PLAN,
    params:
        identity=job_identity("plan"),
    log:
        "logs/plan/{network}.log",
    benchmark:
        layout.BENCHMARKS["plan"]
    script:
        "../scripts/plan.py"
