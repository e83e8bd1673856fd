"""The spectra product's breathing-mode readings: omega_g of each network and of its
flat-faced twin, from the R_g and E_K spectra, the continuum shell and the Hessian."""

from __future__ import annotations

from ... import networks
from . import row

BREATHING_AMPLITUDE = 0.01
"""The radial amplitude (l0) of the primary omega_g reading."""
FLAT = "flatfaced"
"""The network kind of the flat-faced start (the same points on the icosahedron's faces)."""


def primary(rows: list[dict]) -> dict | None:
    """The breathing row of a network nearest the primary amplitude."""
    b = sorted(rows, key=lambda r: abs(r["amplitude"] - BREATHING_AMPLITUDE))
    return b[0] if b else None


def _twin(network: dict) -> str:
    """The regular network of a flat-faced network's (p, q), its rows filed under it."""
    return networks.canonical_name({"kind": "regular", "p": network["p"], "q": network["q"]})


def omega_g(data: dict, products: dict) -> list[dict]:
    """Per network: the highest peak of the R_g(t) spectrum from a radial start of 0.01 l0
    (the primary), every amplitude's R_g and E_K readings, the flat-faced twin's, the
    continuum thin shell and the Hessian's radial modes."""
    rows = data["breathing"]
    out = []
    for b in sorted((r for r in rows if r["network"].get("kind") == FLAT),
                    key=lambda r: r["amplitude"]):
        for key, what in (("omega_g", "R_g spectrum"), ("ek_line", "the E_K line itself"),
                          ("omega_from_ek_spectrum", "E_K line / 2")):
            if b.get(key) is not None:
                out.append(row("omega_g", f"flat:{key}:{b['amplitude']:g}", b[key], None,
                               f"flat-faced start ({b['name']}, every spring at rest "
                               f"length), {what}, radial amplitude {b['amplitude']:g}",
                               network=_twin(b["network"])))
    for name in dict.fromkeys(r["name"] for r in rows if r["network"].get("kind") != FLAT):
        own = sorted((r for r in rows if r["name"] == name), key=lambda r: r["amplitude"])
        p = primary(own)
        out.append(row("omega_g", "rg_peak", p["omega_g"], p.get("omega_resolution"),
                       f"{name}: highest peak of the R_g(t) spectrum, radial start of "
                       f"{p['amplitude']:g} l0 (uncertainty: the spectrum's resolution 2 pi / "
                       "T)", network=name, setup="paper"))
        out += _amplitudes(own, name) + _models(own[0], name)
    return out


def _amplitudes(own: list[dict], name: str) -> list[dict]:
    out = []
    for b in own:
        a = b["amplitude"]
        out.append(row("omega_g", f"rg:{a:g}", b["omega_g"], None,
                       f"R_g spectrum, radial amplitude {a:g} l0", network=name))
        if b.get("omega_from_ek_spectrum") is not None:
            out.append(row("omega_g", f"ek_half:{a:g}", b["omega_from_ek_spectrum"], None,
                           "E_K spectrum / 2 (E_K oscillates at twice a mode frequency), "
                           f"amplitude {a:g}", network=name))
        if b.get("ek_line") is not None:
            out.append(row("omega_g", f"ek_line:{a:g}", b["ek_line"], None,
                           f"the E_K line itself (not halved), amplitude {a:g}", network=name))
    return out


def _models(b: dict, name: str) -> list[dict]:
    out = []
    if b.get("omega_continuum_shell") is not None:
        out.append(row("omega_g", "continuum_shell", b["omega_continuum_shell"], None,
                       f"continuum thin shell, omega = sqrt(3) l0 / R (R = {b['R']:.3g} l0)",
                       network=name))
    for k, m in enumerate(b.get("hessian_radial_modes") or []):
        out.append(row("omega_g", f"hessian_radial:{k + 1}", m["omega"], None,
                       f"Hessian mode with the {k + 1}. largest overlap with a uniform radial "
                       f"displacement (overlap {m['overlap']:.3f})", network=name))
    if b.get("hessian_breathing_rayleigh") is not None:
        out.append(row("omega_g", "rayleigh", b["hessian_breathing_rayleigh"], None,
                       "Rayleigh quotient of the uniform radial displacement", network=name))
    return out
