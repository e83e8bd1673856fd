# Stage 2: relax a network to its lowest-energy shape with LAMMPS (lammps_inputs/in.minimize).


rule minimize:
    input:
        mesh="results/meshes/{network}/mesh.npz",
    output:
        data="results/relaxed/{network}/minimized.data",
        info="results/relaxed/{network}/relax.json",
    params:
        spec=lambda w: network_spec(w.network),
        relaxation=config["relaxation"],
        workdir=lambda w: f"results/relaxed/{w.network}/lammps",
        executable=LAMMPS.get("executable"),
    log:
        "logs/minimize/{network}.log",
    benchmark:
        "results/benchmarks/minimize/{network}.tsv"
    script:
        "../scripts/minimize.py"
