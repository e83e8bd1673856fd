# The reproduction report: every quantitative claim of the paper beside the measurement.


rule reproduction_report:
    input:
        unpack(reads({"products": [p for p in all_products() if p.endswith(".json")]})),
    output:
        # the html flagged for Snakemake's --report
        **{**stage_outputs("report"),
           "html": report(layout.REPORT.format(ext="html"),
                          caption="../report/reproduction.rst",
                          category="Reproduction report")},
    params:
        stage="report",
        job={},
    log:
        "logs/reproduction_report.log",
    benchmark:
        layout.BENCHMARKS["reproduction_report"]
    script:
        "../scripts/job.py"
