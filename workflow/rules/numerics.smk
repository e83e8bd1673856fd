# Numerical experiments behind the 'work_precision' and 'stability' products (LAMMPS runs).


rule work_precision_network:
    input:
        data=f"{layout.RELAXED}/minimized.data",
        relax=f"{layout.RELAXED}/relax.json",
    output:
        rows=layout.WORK_PRECISION_ROWS,
        manifest=manifest(layout.WORK_PRECISION_ROWS),
        lammps=directory(layout.WORK_PRECISION_WORKDIR),
    params:
        stage="work_precision",
        job=job_params("work_precision"),
        workdir=layout.workdir(layout.WORK_PRECISION_WORKDIR),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/work_precision/{network}.log",
    benchmark:
        layout.BENCHMARKS["work_precision"]
    script:
        "../scripts/job.py"


rule stability_cases:
    input:
        **stability_meshes(),
        topologies=stability_topologies(),
    output:
        rows=layout.STABILITY_ROWS,
        manifest=manifest(layout.STABILITY_ROWS),
        lammps=directory(layout.STABILITY_WORKDIR),
    params:
        stage="stability",
        job=job_params("stability"),
        workdir=layout.STABILITY_WORKDIR,
        lammps=LAMMPS_PARAMS,
    log:
        "logs/stability_cases.log",
    benchmark:
        layout.BENCHMARKS["stability"]
    script:
        "../scripts/job.py"
