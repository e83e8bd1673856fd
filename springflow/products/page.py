"""Markdown for the results page: the helpers each product's ``page(data)`` uses."""

from __future__ import annotations


def fmt(x, digits: int = 4) -> str:
    """A value in a table cell: "–" for None, yes/no, 4 significant digits."""
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:.{digits}g}"
    return str(x)


def table(head: list[str], rows: list[list]) -> list[str]:
    """A markdown table (cells through :func:`fmt`, pipes escaped) and a blank line."""
    out = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    out += ["| " + " | ".join(fmt(c).replace("|", "\\|") for c in r) + " |" for r in rows]
    return out + [""]


def label(net: dict) -> str:
    """A network's label (:func:`springflow.networks.label`)."""
    from ..networks import label as _label

    return _label(net)


def prestress(pre: dict | None) -> list[str]:
    """Lines of one prestress comparison (stress-free against strained, one V)."""
    if not pre:
        return []
    if pre.get("V") is None:
        return [f"Prestress: {pre.get('note')}.", ""]
    keys = [k for k in pre["comparisons"][0] if k not in ("stress_free", "strained",
                                                           "difference", "relative", "err",
                                                           "sigmas")] \
        if pre["comparisons"] else []
    return [f"Prestress at V = {pre['V']}: {pre['stress_free_network']} (stress-free) against "
            f"{pre['strained_network']} (max strain {fmt(pre['strained_max_strain'])}); "
            f"{pre['effect']}.", "",
            *table([*keys, f"{pre['observable']} stress-free", "strained", "relative"],
                   [[*(c[k] for k in keys), c["stress_free"], c["strained"], c["relative"]]
                    for c in pre["comparisons"]])]
