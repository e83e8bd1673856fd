# Stage 3: disturbed NVE dynamics of relaxed networks, one LAMMPS job per
# (scene, network, disturbance case), replicas integrated together in that job.

from springflow.scenes import estimated_minutes, job_params, network_size, scene_cases


def nve_minutes(w):
    sc = config["scenes"][w.scene]
    steps = int(round(sc["duration"] / sfc.scene_dt(config, w.scene, w.network)))
    return estimated_minutes(network_size(network_spec(w.network)), sc["replicas"], steps)


wildcard_constraints:
    scene="|".join(config.get("scenes", {}) or ["__none__"]),


rule nve:
    input:
        data="results/relaxed/{network}/minimized.data",
        relax="results/relaxed/{network}/relax.json",
    output:
        run="results/{scene}/{network}/{case}/run.json",
    params:
        scene=lambda w: job_params(config["scenes"][w.scene], w.case,
                                   sfc.scene_dt(config, w.scene, w.network)),
        spec=lambda w: network_spec(w.network),
        workdir=lambda w: f"results/{w.scene}/{w.network}/{w.case}/lammps",
        executable=LAMMPS.get("executable"),
        nprocs=LAMMPS.get("nprocs", 1),
    resources:
        tasks=LAMMPS.get("nprocs", 1),
        mem_mb=lambda w: 500 + network_size(network_spec(w.network))
        * config["scenes"][w.scene]["replicas"] // 50,
        runtime=nve_minutes,
    log:
        "logs/nve/{scene}/{network}/{case}.log",
    benchmark:
        "results/benchmarks/nve/{scene}/{network}/{case}.tsv"
    script:
        "../scripts/nve.py"


rule modes:
    input:
        mesh="results/meshes/{network}/mesh.npz",
        data="results/relaxed/{network}/minimized.data",
    output:
        json="results/modes/{network}/modes.json",
    params:
        thresholds=config.get("modes", {}).get("soft_thresholds", [1e-6, 1e-4]),
    log:
        "logs/modes/{network}.log",
    script:
        "../scripts/modes.py"
