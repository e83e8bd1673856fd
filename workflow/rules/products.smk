# Products: one rule per product the config enables, each run as a job of the stage
# "product" (springflow.pipeline) from the registry springflow.products.PRODUCTS
# (inputs, options, caption and category per product). The job writes the figure's
# per-panel caption (<product>.caption.md) beside it; the Snakemake report renders that
# file as the figure's caption (read when the report is made).

for _name in enabled_products(config):
    _product = PRODUCTS[_name]

    rule:
        name:
            _name
        input:
            unpack(reads(_product.inputs(config))),
        output:
            # the png flagged for Snakemake's --report, with its caption
            **{**stage_outputs("product", product=_name),
               "png": report(layout.FIGURE.format(product=_name, ext="png"),
                             caption=os.path.abspath(
                                 layout.FIGURE.format(product=_name, ext="caption.md")),
                             category=_product.category)},
        params:
            stage="product",
            labels={"product": _name},
            job=_product.options(config),  # a product's parameters: its options
        log:
            f"logs/{_name}.log",
        benchmark:
            layout.BENCHMARKS["product"].format(product=_name)
        script:
            "../scripts/job.py"
