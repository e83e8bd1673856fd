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
        workdir=lambda w: f"{layout.RELAXED.format(network=w.network)}/lammps",
        executable=LAMMPS["executable"],
    log:
        "logs/minimize/{network}.log",
    benchmark:
        "results/benchmarks/minimize/{network}.tsv"
    script:
        "../scripts/minimize.py"
