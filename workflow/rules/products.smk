# Products: one rule per product the config enables, each run as a job of the stage
# "product" (springflow.stages.registry) from the registry springflow.products.PRODUCTS
# (inputs, options, caption and category per product). The job writes the figure's
# per-panel caption (<product>.caption.md) beside it; the Snakemake report renders that
# file as the figure's caption (read when the report is made).

for _name in enabled_products(config):
    _product = PRODUCTS[_name]

    rule:
        name:
            _name
        input:
            **_product.inputs(config),
        output:
            png=report(layout.FIGURE.format(product=_name, ext="png"),
                       caption=os.path.abspath(
                           layout.FIGURE.format(product=_name, ext="caption.md")),
                       category=_product.CATEGORY),
            pdf=layout.FIGURE.format(product=_name, ext="pdf"),
            json=layout.FIGURE.format(product=_name, ext="json"),
            caption=layout.FIGURE.format(product=_name, ext="caption.md"),
            manifest=manifest(layout.FIGURE.format(product=_name, ext="json")),
        params:
            stage="product",
            labels={"product": _name},
            job=registry.stage_params("product", config, product=_name),
        log:
            f"logs/{_name}.log",
        benchmark:
            layout.BENCHMARKS["product"].format(product=_name)
        script:
            "../scripts/job.py"
