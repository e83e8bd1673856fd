# Products of the relaxed shapes: 'shapes' (paper Fig. 1) and 'stress_free_study'.


rule shapes:
    input:
        relax=expand("results/relaxed/{network}/relax.json", network=config["shapes"]["networks"]),
        mesh=expand("results/meshes/{network}/mesh.npz", network=config["shapes"]["networks"]),
        data=expand("results/relaxed/{network}/minimized.data", network=config["shapes"]["networks"]),
    output:
        png=report("results/figures/shapes.png", caption="../report/shapes.rst",
                     category="Geometry"),
        pdf="results/figures/shapes.pdf",
        json="results/figures/shapes.json",
    params:
        names=config["shapes"]["networks"],
    log:
        "logs/shapes.log",
    script:
        "../scripts/shapes.py"


rule stress_free_study:
    input:
        relax=expand("results/relaxed/{network}/relax.json", network=sfc.study_networks(config)),
        topo=expand("results/meshes/{network}/topology.json", network=sfc.study_networks(config)),
    output:
        png=report("results/figures/stress_free_study.png", caption="../report/stress_free_study.rst",
                     category="Geometry"),
        pdf="results/figures/stress_free_study.pdf",
        json="results/figures/stress_free_study.json",
    log:
        "logs/stress_free_study.log",
    script:
        "../scripts/stress_free_study.py"
