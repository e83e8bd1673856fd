"""The products: one module each, one registry, one runner (:mod:`.base`).

The registry :data:`PRODUCTS` drives the workflow's product rules and its ``all`` target,
the reproduction report's list of products and the Snakemake report's captions (each
product's ``caption`` and its panels' captions, :func:`springflow.plotting.caption`, which
the product's job writes to ``<product>.caption.md``). To add a product, see
docs/architecture.md.
"""

from __future__ import annotations

from . import (
    crumpling,
    energy_ratio,
    shapes,
    spectra,
    speeds,
    stability,
    stress_free_study,
    work_precision,
)
from .base import Product, enabled, make, public

PRODUCTS = {p.name: p for p in (
    shapes.PRODUCT, stress_free_study.PRODUCT, energy_ratio.PRODUCT, spectra.PRODUCT,
    crumpling.PRODUCT, speeds.PRODUCT, speeds.GAUSSIAN, work_precision.PRODUCT,
    stability.PRODUCT)}
"""Every product by name, in the order the workflow lists them."""


def relax_path(config: dict, label: str) -> dict:
    """The relaxation path with file label ``label`` (declared by the product that has a
    ``relax_path_spec``)."""
    for product in PRODUCTS.values():
        if product.relax_path_spec is not None:
            if (spec := product.relax_path_spec(config, label)) is not None:
                return spec
    raise ValueError(f"no relaxation path is labelled {label!r}")


def enabled_products(config: dict) -> list[str]:
    """Names of the products the config asks for."""
    return [n for n, m in PRODUCTS.items() if enabled(m, config)]


__all__ = ["PRODUCTS", "Product", "enabled", "enabled_products", "make", "public"]
