"""The products: one module each, one registry, one runner (:mod:`.base`).

The registry :data:`PRODUCTS` drives the workflow's product rules and its ``all`` target,
the reproduction report's list of products and the Snakemake report's captions (each
module's ``CAPTION`` and its panels' captions, :func:`springflow.plotting.caption`, which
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
    speeds_gaussian,
    stability,
    stress_free_study,
    work_precision,
)
from .base import enabled, make, public

PRODUCTS = {m.NAME: m for m in (shapes, stress_free_study, energy_ratio, spectra, crumpling,
                                speeds, speeds_gaussian, work_precision, stability)}
"""Every product by name, in the order the workflow lists them."""


def enabled_products(config: dict) -> list[str]:
    """Names of the products the config asks for."""
    return [n for n, m in PRODUCTS.items() if enabled(m, config)]


__all__ = ["PRODUCTS", "enabled", "enabled_products", "make", "public"]
