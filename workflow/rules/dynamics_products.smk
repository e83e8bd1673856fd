# Products of the dynamics: 'spectra', 'crumpling', 'speeds', 'speeds_gaussian'.


def modes_of(networks):
    return expand("results/modes/{network}/modes.json", network=list(dict.fromkeys(networks)))


def scene_networks(*scenes):
    return [n for s in scenes for n in config["scenes"][s]["networks"]]


if config.get("spectra"):

    rule spectra:
        input:
            main=lambda w: scene_runs(config["spectra"]["main_scene"]),
            table=lambda w: scene_runs(config["spectra"]["table_scene"]),
            breathing=lambda w: scene_runs(config["spectra"]["breathing_scene"]),
            modes=lambda w: modes_of(scene_networks(config["spectra"]["table_scene"],
                                                    config["spectra"]["breathing_scene"])),
        output:
            png=report("results/figures/spectra.png", caption="../report/spectra.rst",
                     category="Dynamics"),
            pdf="results/figures/spectra.pdf",
            json="results/figures/spectra.json",
        params:
            rule={k: config["spectra"].get(k) for k in ("fraction", "windows")},
        log:
            "logs/spectra.log",
        script:
            "../scripts/spectra.py"


if config.get("crumpling"):

    rule crumpling:
        input:
            runs=lambda w: [r for s in config["crumpling"]["scenes"] for r in scene_runs(s)],
        output:
            png=report("results/figures/crumpling.png", caption="../report/crumpling.rst",
                     category="Dynamics"),
            pdf="results/figures/crumpling.pdf",
            json="results/figures/crumpling.json",
        params:
            threshold=config.get("crumpling", {}).get("threshold"),
            series_network=config.get("crumpling", {}).get("series_network"),
            snapshot_gamma=config.get("crumpling", {}).get("snapshot_gamma", 0.0),
        log:
            "logs/crumpling.log",
        script:
            "../scripts/crumpling.py"


rule speeds:
    input:
        runs=lambda w: scene_runs(config[w.product]["scene"]),
    output:
        png=report("results/figures/{product}.png",
                   caption="../report/speeds.rst", category="Dynamics"),
        pdf="results/figures/{product}.pdf",
        json="results/figures/{product}.json",
    wildcard_constraints:
        product="speeds|speeds_gaussian",
    params:
        kind=lambda w: "uniform" if w.product == "speeds" else "gaussian",
    log:
        "logs/{product}.log",
    script:
        "../scripts/speeds.py"
