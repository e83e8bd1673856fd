"""The stress-free study's readings: the fraction of amorphous networks that relax
stress-free, per V and method, and pooled."""

from __future__ import annotations

from . import collect, row


def _methods(data: dict, method: str) -> list[dict]:
    return sorted((m for m in data.get("methods") or []
                   if m["method"] == method and m.get("tried")), key=lambda m: m["V"])


def fraction(data: dict, products: dict) -> list[dict]:
    """One descent from each built network (the paper relaxes each network once) per V,
    the largest V's as the primary; the multi-start fraction per V; every network pooled.
    Counts: 'all' is refuted by one counterexample, so no interval widens them."""
    out = []
    direct = _methods(data, "direct")
    if direct:
        m = direct[-1]
        out.append(row("stress_free_fraction", "direct_largest_V", m["fraction"], None,
                       f"one descent from each built network at V = {m['V']}: "
                       f"{m['stress_free']} of {m['tried']} stress-free (a count: one "
                       f"counterexample refutes 'all'; 95% Wilson [{m['low']:.2f}, "
                       f"{m['high']:.2f}] for the fraction)", n=m["tried"], setup="paper",
                       V=m["V"]))
    for method, what in (("direct", "one descent"), ("multistart", "multi-start")):
        for m in _methods(data, method):
            out.append(row("stress_free_fraction", f"{method}:{m['V']}", m["fraction"], None,
                           f"{what}, V = {m['V']}: {m['stress_free']} of {m['tried']} "
                           "(a count)", n=m["tried"], V=m["V"],
                           setup="paper" if method == "direct" and m["V"] >= 100
                           else "sensitivity"))
    rows = data["networks"]
    if rows:
        k = sum(r["stress_free"] for r in rows)
        out.append(row("stress_free_fraction", "pooled", k / len(rows), None,
                       f"every network of the study pooled (multi-start), {k} of "
                       f"{len(rows)} (V = {sorted({r['V'] for r in rows})})", n=len(rows)))
    return out


def readings(data: dict, products: dict) -> list[dict]:
    """The stress-free study's table of readings (:mod:`springflow.products.tables`)."""
    return collect(data, products, (fraction,))
