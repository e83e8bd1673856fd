"""The paper's quantitative claims, one module per section of the paper, each claim one
record (:class:`springflow.report.base.Claim`)."""

from __future__ import annotations

from . import crumpling, energy, geometry, numerics, spectra, speeds

CLAIMS = [*geometry.CLAIMS, *spectra.CLAIMS, *crumpling.CLAIMS, *energy.CLAIMS,
          *speeds.CLAIMS, *numerics.CLAIMS]
"""Every claim, in the report's order."""

__all__ = ["CLAIMS"]
