# The reproduction report: every quantitative claim of the paper beside the measurement.

rule reproduction_report:
    input:
        lambda w: [p for p in all_products() if p.endswith(".json")],
    output:
        md="results/report/reproduction.md",
        html="results/report/reproduction.html",
        json="results/report/reproduction.json",
    log:
        "logs/reproduction_report.log",
    script:
        "../scripts/reproduction_report.py"
