# The reproduction report: every quantitative claim of the paper beside the measurement.

REPORT_PRODUCTS = ["shapes", "stress_free_study", "energy_ratio", "spectra", "crumpling",
                   "speeds", "speeds_gaussian", "work_precision", "stability"]


rule reproduction_report:
    input:
        lambda w: [f"results/figures/{p}.json" for p in REPORT_PRODUCTS
                   if p in ("shapes", "stress_free_study") or config.get(p)],
    output:
        md="results/report/reproduction.md",
        html="results/report/reproduction.html",
        json="results/report/reproduction.json",
    log:
        "logs/reproduction_report.log",
    script:
        "../scripts/reproduction_report.py"
