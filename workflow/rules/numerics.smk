# Numerical experiments behind the 'work_precision' and 'stability' products (LAMMPS runs).


rule work_precision_network:
    input:
        unpack(stage_inputs("work_precision")),
    output:
        **stage_outputs("work_precision"),
    params:
        stage="work_precision",
        job=job_params("work_precision"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/work_precision/{network}.log",
    benchmark:
        layout.BENCHMARKS["work_precision"]
    script:
        "../scripts/job.py"


rule stability_cases:
    input:
        unpack(stage_inputs("stability")),
    output:
        **stage_outputs("stability"),
    params:
        stage="stability",
        job=job_params("stability"),
        lammps=LAMMPS_PARAMS,
    log:
        "logs/stability_cases.log",
    benchmark:
        layout.BENCHMARKS["stability"]
    script:
        "../scripts/job.py"
