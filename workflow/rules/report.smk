# The reproduction report: every quantitative claim of the paper beside the measurement.


rule reproduction_report:
    input:
        products=[p for p in all_products() if p.endswith(".json")],
    output:
        md=layout.REPORT.format(ext="md"),
        html=report(layout.REPORT.format(ext="html"), caption="../report/reproduction.rst",
                    category="Reproduction report"),
        json=layout.REPORT.format(ext="json"),
        summary=layout.REPORT.format(ext="summary.png"),
        manifest=manifest(layout.REPORT.format(ext="json")),
    params:
        stage="report",
        job={},
    log:
        "logs/reproduction_report.log",
    benchmark:
        layout.BENCHMARKS["reproduction_report"]
    script:
        "../scripts/job.py"
