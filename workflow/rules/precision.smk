# Products 'work_precision' and 'stability'.

if config.get("work_precision"):

    rule work_precision_network:
        input:
            data="results/relaxed/{network}/minimized.data",
        output:
            rows="results/work_precision/{network}/rows.json",
        params:
            spec=lambda w: network_spec(w.network),
            sweep=config.get("work_precision"),
            workdir=lambda w: f"results/work_precision/{w.network}/lammps",
            executable=LAMMPS.get("executable"),
        log:
            "logs/work_precision/{network}.log",
        benchmark:
            "results/benchmarks/work_precision/{network}.tsv"
        script:
            "../scripts/work_precision_network.py"

    rule work_precision:
        input:
            rows=expand("results/work_precision/{network}/rows.json",
                        network=config.get("work_precision", {}).get("networks", [])),
        output:
            png=report("results/figures/work_precision.png", caption="../report/work_precision.rst",
                     category="Numerics"),
            pdf="results/figures/work_precision.pdf",
            json="results/figures/work_precision.json",
        log:
            "logs/work_precision.log",
        script:
            "../scripts/work_precision.py"


if config.get("stability"):

    rule stability:
        output:
            png=report("results/figures/stability.png", caption="../report/stability.rst",
                     category="Numerics"),
            pdf="results/figures/stability.pdf",
            json="results/figures/stability.json",
        params:
            budget=config.get("stability", {}).get("energy_budget", 1e-4),
            large_p=config.get("stability", {}).get("large_p", 32),
            c=sfc.error_coefficient(config),
            workdir="results/stability/lammps",
            executable=LAMMPS.get("executable"),
        log:
            "logs/stability.log",
        benchmark:
            "results/benchmarks/stability.tsv"
        script:
            "../scripts/stability.py"
