"""What changed between two reproduction reports, claim by claim, and why."""

from __future__ import annotations

SIZE_MATCHED = ("gamma_c_ratio", "critical_strain_amorphous", "critical_strain_regular")
"""Claims whose networks the verdicts issue changed to size-matched families."""


def verdict_changes(previous: dict, now: dict) -> list[dict]:
    """Every claim whose verdict or kind differs between two reports, with why: a claim
    new since the previous one, a primary reading changed this round (the claim's
    ``previous_primary``), the size-matched Gamma_c families, a new kind, or else the
    measurement itself (more networks, longer statistics, a bug fixed: the claim's how)."""
    old = {c["id"]: c for c in previous.get("claims", [])}
    out = []
    for c in now.get("claims", []):
        o = old.get(c["id"])
        if o is not None and o["verdict"] == c["verdict"] and o.get("kind") == c.get("kind"):
            continue
        if o is None:
            why = "a claim added this round"
        elif c.get("previous_primary"):
            why = f"primary reading now: {c['how']}"
        elif c["id"] in SIZE_MATCHED:
            why = "size-matched networks: Gamma_c where tau_c diverges, per family"
        elif o.get("kind") != c.get("kind"):
            why = f"kind {o.get('kind', 'physics')} -> {c.get('kind')}"
        else:
            why = f"the measurement: {c['how']}"
        out.append({"id": c["id"], "previous": None if o is None else o["verdict"],
                    "previous_measured": None if o is None else o.get("measured_value"),
                    "now": c["verdict"], "measured": c.get("measured_value"), "why": why})
    return out
