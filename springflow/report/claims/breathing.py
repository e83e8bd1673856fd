"""The breathing-mode readings of the spectra claims: omega_g of a network and of its
flat-faced twin, from the R_g and E_K spectra, the continuum shell and the Hessian."""

from __future__ import annotations

from ..base import Reading, get

PRODUCT = "spectra"
BREATHING_AMPLITUDE = 0.01
"""The radial amplitude (l0) of the primary omega_g reading."""


FLAT = "flatfaced"
"""The network kind of the flat-faced start (the same points on the icosahedron's faces)."""


def _breathing(p, c, flat=False):
    """The breathing rows of the claim's network, or of its flat-faced twin."""
    rows = get(p, PRODUCT)["breathing"]
    if flat:
        return [r for r in rows if r["network"].get("kind") == FLAT
                and (r["network"].get("p"), r["network"].get("q"))
                == (c.network.get("p"), c.network.get("q"))]
    return [r for r in rows if r["name"] == c.network_name]


def omega_g_primary(p, c):
    b = sorted(_breathing(p, c), key=lambda r: abs(r["amplitude"] - BREATHING_AMPLITUDE))
    return (b[0]["omega_g"], b[0].get("omega_resolution"),
            f"{b[0]['name']}: highest peak of the R_g(t) spectrum, radial start of "
            f"{b[0]['amplitude']:g} l0 (uncertainty: the spectrum's resolution 2 pi / T)"
            ) if b else (None, None, "")


def omega_g_readings(p, claim):
    out = []
    tol, unit, ref = claim.tolerance, claim.unit, claim.paper_value
    for b in sorted(_breathing(p, claim, flat=True), key=lambda r: r["amplitude"]):
        for key, what in (("omega_g", "R_g spectrum"), ("ek_line", "the E_K line itself"),
                          ("omega_from_ek_spectrum", "E_K line / 2")):
            if b.get(key) is not None:
                out.append(Reading(f"flat-faced start ({b['name']}, every spring at rest "
                                   f"length), {what}, radial amplitude {b['amplitude']:g}",
                                   b[key], None, ref, tol, unit))
    rows = sorted(_breathing(p, claim), key=lambda r: r["amplitude"])
    for b in rows:
        out.append(Reading(f"R_g spectrum, radial amplitude {b['amplitude']:g} l0",
                           b["omega_g"], None, ref, tol, unit))
        if b.get("omega_from_ek_spectrum") is not None:
            out.append(Reading(f"E_K spectrum / 2 (E_K oscillates at twice a mode frequency), "
                               f"amplitude {b['amplitude']:g}", b["omega_from_ek_spectrum"],
                               None, ref, tol, unit))
        if b.get("ek_line") is not None:
            out.append(Reading(f"the E_K line itself (not halved), amplitude "
                               f"{b['amplitude']:g}", b["ek_line"], None, ref, tol, unit))
    if rows and rows[0].get("omega_continuum_shell") is not None:
        out.append(Reading(f"continuum thin shell, omega = sqrt(3) l0 / R (R = "
                           f"{rows[0]['R']:.3g} l0)", rows[0]["omega_continuum_shell"], None,
                           ref, tol, unit))
    if rows and rows[0].get("hessian_radial_modes"):
        for k, m in enumerate(rows[0]["hessian_radial_modes"]):
            out.append(Reading(f"Hessian mode with the {k + 1}. largest overlap with a uniform "
                               f"radial displacement (overlap {m['overlap']:.3f})",
                               m["omega"], None, ref, tol, unit))
    if rows and rows[0].get("hessian_breathing_rayleigh") is not None:
        out.append(Reading("Rayleigh quotient of the uniform radial displacement",
                           rows[0]["hessian_breathing_rayleigh"], None, ref, tol, unit))
    return out
