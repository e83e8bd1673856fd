# Products: one rule per product the config enables, all made by one script from the
# registry springflow.products.PRODUCTS (inputs, options, caption and category per product;
# workflow/report/product.rst renders the product's CAPTION in the Snakemake report).

for _name in enabled_products(config):
    _product = PRODUCTS[_name]

    rule:
        name:
            _name
        input:
            **_product.inputs(config),
        output:
            png=report(layout.FIGURE.format(product=_name, ext="png"),
                       caption="../report/product.rst", category=_product.CATEGORY),
            pdf=layout.FIGURE.format(product=_name, ext="pdf"),
            json=layout.FIGURE.format(product=_name, ext="json"),
        params:
            product=_name,
            inputs=_product.inputs(config),
            options=_product.options(config),
            caption=_product.CAPTION,
        log:
            f"logs/{_name}.log",
        script:
            "../scripts/product.py"
