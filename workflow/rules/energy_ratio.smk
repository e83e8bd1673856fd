# Product 'energy_ratio': E_K/E_P against time, late-time ratios, the bond-strain law.


def scene_runs(scene):
    sc = config["scenes"][scene]
    return [f"results/{scene}/{net}/{case}/run.json"
            for net in sc["networks"] for case in scene_cases(sc)]


def energy_ratio_networks():
    er = config["energy_ratio"]
    return list(dict.fromkeys(config["scenes"][er["series_scene"]]["networks"]))


rule energy_ratio:
    input:
        series=lambda w: scene_runs(config["energy_ratio"]["series_scene"]),
        strain=lambda w: [r for s in config["energy_ratio"]["strain_scenes"]
                          for r in scene_runs(s)],
        modes=lambda w: expand("results/modes/{network}/modes.json",
                               network=energy_ratio_networks()),
    output:
        png=report("results/figures/energy_ratio.png", caption="../report/energy_ratio.rst",
                     category="Dynamics"),
        pdf="results/figures/energy_ratio.pdf",
        json="results/figures/energy_ratio.json",
    params:
        networks=lambda w: energy_ratio_networks(),
        late_time=config.get("energy_ratio", {}).get("late_time", 50.0),
        blocks=config.get("energy_ratio", {}).get("blocks", 10),
    log:
        "logs/energy_ratio.log",
    script:
        "../scripts/energy_ratio.py"
