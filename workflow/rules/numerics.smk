# Numerical experiments behind the 'work_precision' and 'stability' products (LAMMPS runs).



rule work_precision_network:
    input:
        data=f"{layout.RELAXED}/minimized.data",
        relax=f"{layout.RELAXED}/relax.json",
    output:
        rows=layout.WORK_PRECISION_ROWS,
    params:
        spec=lambda w: network_spec(w.network),
        sweep=lambda w: integrity.stage_params("work_precision", config,
                                                network=w.network)["sweep"],
        workdir=layout.workdir(layout.WORK_PRECISION_WORKDIR),
        identity=job_identity("work_precision"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/work_precision/{network}.log",
    benchmark:
        layout.BENCHMARKS["work_precision"]
    script:
        "../scripts/work_precision_network.py"


rule stability_cases:
    input:
        **stability_meshes(),
        topologies=stability_topologies(),
    output:
        rows=layout.STABILITY_ROWS,
    params:
        options=section("stability", config),
        error_coefficient=ERROR_COEFFICIENT,
        meshes=stability_meshes(),
        workdir=layout.STABILITY_WORKDIR,
        identity=job_identity("stability"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/stability_cases.log",
    benchmark:
        layout.BENCHMARKS["stability"]
    script:
        "../scripts/stability_cases.py"
