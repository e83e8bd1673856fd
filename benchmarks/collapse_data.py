"""The collapse rows the benchmarks replay and price crumpling with: the ``collapse`` list
of a product's crumpling.json, or of the fixed 60-replica record ``FIXED60``.

``FIXED60`` keeps the collapse rows of the last reference made with the fixed design (60
replicas at every network and Gamma; shipped at 9ad57ed, its sha256 recorded inside). The
re-shipped reference ran the sequential design, whose undecided cases alone have 60
replicas, so replaying or pricing another design needs the fixed record.
"""

from __future__ import annotations

import gzip
import json
from pathlib import Path

FIXED60 = Path(__file__).resolve().parent / "data" / "fixed60-crumpling-collapse.json.gz"


def load_collapse(path: str | Path) -> list[dict]:
    """The ``collapse`` rows of a crumpling.json or of a gzipped record such as FIXED60."""
    path = Path(path)
    raw = path.read_bytes()
    return json.loads(gzip.decompress(raw) if path.suffix == ".gz" else raw)["collapse"]
