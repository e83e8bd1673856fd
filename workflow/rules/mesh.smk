# Stage 1: build a network (Caspar-Klug or amorphous) and write its LAMMPS data file.


rule build_mesh:
    output:
        data="results/meshes/{network}/network.data",
        mesh="results/meshes/{network}/mesh.npz",
        info="results/meshes/{network}/topology.json",
    params:
        spec=lambda w: network_spec(w.network),
    log:
        "logs/build_mesh/{network}.log",
    script:
        "../scripts/build_mesh.py"
