# Stage 1: build a network (any kind of springflow.networks) and write its LAMMPS data file;
# plan: its omega_max as built, for scenes that choose dt from their energy budget.


rule build_mesh:
    output:
        data=f"{layout.MESH}/network.data",
        mesh=f"{layout.MESH}/mesh.npz",
        info=f"{layout.MESH}/topology.json",
    params:
        spec=lambda w: network_spec(w.network),
    log:
        "logs/build_mesh/{network}.log",
    script:
        "../scripts/build_mesh.py"


rule plan:
    input:
        mesh=f"{layout.MESH}/mesh.npz",
        topology=f"{layout.MESH}/topology.json",
    output:
        json=layout.PLAN,
    log:
        "logs/plan/{network}.log",
    script:
        "../scripts/plan.py"
