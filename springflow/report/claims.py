"""The paper's quantitative claims, each with how it is measured from the product JSONs."""

from __future__ import annotations

import math

import numpy as np

from .. import networks
from . import Claim, Reading, Tolerance


def _get(products: dict, name: str) -> dict:
    if name not in products:
        raise KeyError(name)
    return products[name]


def _rows(p, name, key="networks"):
    return _get(p, name)[key]


def _f_regular(p):
    rows = [r for r in _rows(p, "shapes") if networks.family(r["network"]) == "regular"]
    bad = [3 * r["V"] - 6 - r["E"] for r in rows]
    vt = [r["V"] - 10 * (r["network"]["p"] ** 2 + r["network"]["p"] * r["network"]["q"]
                         + r["network"]["q"] ** 2) - 2 for r in rows]
    how = f"max |f| and |V - 10T - 2| over {len(rows)} regular networks"
    return float(max(abs(b) for b in bad + vt)), 0.0, how


def _f_amorphous(p):
    rows = _get(p, "stress_free_study")["networks"]
    shapes = [r for r in _rows(p, "shapes") if networks.family(r["network"]) == "amorphous"]
    vals = [3 * r["V"] - 6 - r["E"] for r in shapes]
    how = f"{len(shapes)} amorphous networks of shapes ({len(rows)} more in the study)"
    return float(max(abs(v) for v in vals)), 0.0, how


def _stress_free_fraction(p):
    rows = _get(p, "stress_free_study")["networks"]
    k = sum(r["stress_free"] for r in rows)
    sizes = sorted({r["V"] for r in rows})
    return k / len(rows), None, f"{k} of {len(rows)} amorphous networks (V = {sizes})"


def _row(p, name, product="shapes"):
    for r in _rows(p, product):
        if r.get("name") == name:
            return r
    return None


def _shape_value(name, key):
    def f(p):
        r = _row(p, name)
        if r is None:
            return None, None, f"{name} not in shapes"
        return r[key], None, name
    return f


def _disclination_curvature(p):
    r = _row(p, "regular_p7_q0")
    k = np.array(r["disclination_curvature"])
    return float(k.mean()), float(k.std()), "mean (std) over the 12 five-fold vertices of (7,0)"


def _total_curvature_dev(p):
    r = _row(p, "regular_p7_q0")
    k = np.array(r["disclination_curvature"])
    return abs(k.sum() / (4 * math.pi) - 1.0), None, (
        "(7,0): |sum of the 12 disclinations' angle deficits / 4 pi - 1| (the paper's sum)")


def _curvature_readings(p):
    r = _row(p, "regular_p7_q0")
    return [Reading("sum over every vertex (4 pi for any closed polyhedron, Gauss-Bonnet)",
                    abs(r["total_curvature_over_4pi"] - 1.0), None, 1.6e-5,
                    Tolerance("max", 0.0), "1 (relative)", "paper")]


def _path_readings(key, paper, tol, unit, name="regular_p7_q0"):
    """The claim's quantity along each relaxation path of ``shapes.relaxation_paths``."""
    def f(p):
        out = []
        for r in _get(p, "shapes").get("relaxation_paths") or []:
            if r["network"] != name:
                continue
            soft = ", ".join(f"{v} below {k}" for k, v in r["soft_modes"].items())
            out.append(Reading(f"{r['minimizer']} to dl_c = {r['dl_c']:g} ({r['iterations']} "
                               f"iterations; soft modes: {soft})", r[key], None, paper, tol,
                               unit))
        return out
    return f


def _stress_free_identity(name):
    """identity where the network is stress-free (every triangle equilateral, so every
    deficit is fixed by the triangles: pi/3 at a five-fold vertex, 0 elsewhere)."""
    def f(p):
        r = _row(p, name)
        return "identity" if r is not None and r.get("stress_free") else "physics"
    return f


def _period(p, pred):
    t = [r for r in _get(p, "spectra")["table"] if pred(r)]
    v = np.array([r["period_M"] for r in t])
    return v


def _period_small_gamma(p):
    v = _period(p, lambda r: r["gamma"] <= 0.01)
    how = f"median (std) over {len(v)} networks x Gamma <= 0.01"
    return float(np.median(v)), float(v.std()), how


def _period_gamma_ratio(p):
    hi = _period(p, lambda r: r["gamma"] >= 0.2)
    lo = _period(p, lambda r: r["gamma"] <= 1e-6)
    how = "median period at Gamma = 0.2 over Gamma = 1e-6"
    return float(np.median(hi) / np.median(lo)), None, how


def _cut_periods(p, pred, cut):
    t = [r for r in _get(p, "spectra")["table"] if pred(r) and "period_M_by_cut" in r]
    return np.array([r["period_M_by_cut"][cut] for r in t if cut in r["period_M_by_cut"]])


def _cuts(p):
    t = _get(p, "spectra")["table"]
    return list(t[0].get("period_M_by_cut", {})) if t else []


def _t_i_period(p, gamma_pred):
    """2 pi / omega_M from the T_i statistics of the main spectra runs."""
    out = []
    for c in _get(p, "spectra")["cases"]:
        ti = c.get("omega_M_from_T_i") or {}
        if gamma_pred(c["gamma"]) and ti.get("median"):
            out.append((c, 2 * np.pi / ti["median"]))
    return out


def _period_readings(p):
    out = []
    for cut in _cuts(p):
        v = _cut_periods(p, lambda r: r["gamma"] <= 0.01, cut)
        if len(v):
            out.append(Reading(f"amplitude cut {cut}: median period over {len(v)} networks x "
                               "Gamma <= 0.01", float(np.median(v)), float(v.std()), 1.4,
                               Tolerance("abs", 0.1), "tau0"))
    for c, per in _t_i_period(p, lambda g: g <= 0.01):
        fine = "" if c["omega_M_from_T_i"].get("fine_enough") else " (sampled coarser than 0.01)"
        out.append(Reading(f"T_i statistics: median separation of E_K maxima, {c['name']}, "
                           f"Gamma = {c['gamma']:g}{fine}", per, None, 1.4,
                           Tolerance("abs", 0.1), "tau0"))
    return out


def _gamma_ratio_readings(p):
    out = []
    for cut in _cuts(p):
        hi = _cut_periods(p, lambda r: r["gamma"] >= 0.2, cut)
        lo = _cut_periods(p, lambda r: r["gamma"] <= 1e-6, cut)
        if len(hi) and len(lo):
            out.append(Reading(f"amplitude cut {cut}: median period at Gamma = 0.2 over "
                               "Gamma = 1e-6", float(np.median(hi) / np.median(lo)), None, 1.0,
                               Tolerance("abs", 0.1), "1 (ratio)"))
    ti = _t_i_period(p, lambda g: True)
    hi = [per for c, per in ti if c["gamma"] >= 0.2]
    lo = [per for c, per in ti if c["gamma"] <= 1e-6]
    if hi and lo:
        out.append(Reading("T_i statistics of the main runs: period at Gamma = 0.2 over "
                           "Gamma = 1e-6", float(np.median(hi) / np.median(lo)), None, 1.0,
                           Tolerance("abs", 0.1), "1 (ratio)"))
    return out


def _period_regularity_ratio(p):
    am = _period(p, lambda r: networks.family(r["network"]) == "amorphous" and r["gamma"] <= 0.01)
    rg = _period(p, lambda r: networks.family(r["network"]) == "regular" and r["gamma"] <= 0.01)
    return float(np.median(am) / np.median(rg)), None, "amorphous over regular, Gamma <= 0.01"


def _omega_g(p):
    b = sorted(_get(p, "spectra")["breathing"], key=lambda r: abs(r["amplitude"] - 0.01))
    return (b[0]["omega_g"], None, f"{b[0]['name']}: highest peak of the R_g(t) spectrum, "
            f"radial start of {b[0]['amplitude']:g} l0") if b else (None, None, "")


def _omega_g_readings(p):
    out = []
    tol, unit = Tolerance("rel", 0.1), "1/tau0"
    rows = sorted(_get(p, "spectra")["breathing"], key=lambda r: r["amplitude"])
    for b in rows:
        out.append(Reading(f"R_g spectrum, radial amplitude {b['amplitude']:g} l0",
                           b["omega_g"], None, 0.86, tol, unit))
        if b.get("omega_from_ek_spectrum") is not None:
            out.append(Reading(f"E_K spectrum / 2 (E_K oscillates at twice a mode frequency), "
                               f"amplitude {b['amplitude']:g}", b["omega_from_ek_spectrum"],
                               None, 0.86, tol, unit))
    if rows and rows[0].get("hessian_radial_modes"):
        for k, m in enumerate(rows[0]["hessian_radial_modes"]):
            out.append(Reading(f"Hessian mode with the {k + 1}. largest overlap with a uniform "
                               f"radial displacement (overlap {m['overlap']:.3f})",
                               m["omega"], None, 0.86, tol, unit))
    if rows and rows[0].get("hessian_breathing_rayleigh") is not None:
        out.append(Reading("Rayleigh quotient of the uniform radial displacement",
                           rows[0]["hessian_breathing_rayleigh"], None, 0.86, tol, unit))
    return out


def _collapse(p, gamma, name="regular_p7_q0"):
    for c in _get(p, "crumpling")["collapse"]:
        if c["name"] == name and abs(c["gamma"] - gamma) < 1e-9:
            return c
    return None


def _tau_c_readings(gamma):
    """Every reading of tau_c, each with the paper's statistic (mean over the collapsed
    replicas) and the Kaplan-Meier median."""
    def f(p):
        c = _collapse(p, gamma)
        if c is None or "tau_c_by_reading" not in c:
            return []
        paper = PAPER_TAU_C[gamma]
        out = []
        for key, rd in c["tau_c_by_reading"].items():
            what = ("the onset-to-end duration (deepest crossing minus the last time above "
                    f"{rd.get('plateau', 0.9):g})" if key == "onset_to_end"
                    else f"the first time R_g^2/R^2 < {key}")
            sd = rd["sd_collapsed"] if rd["sd_collapsed"] is not None else float("nan")
            n = max(rd["collapsed"], 1)
            out.append(Reading(f"{what}: mean over the {rd['collapsed']} of {rd['replicas']} "
                               "replicas collapsed (the paper's statistic)",
                               rd["mean_collapsed"], sd / math.sqrt(n), paper,
                               Tolerance("rel", 0.3), "tau0"))
            lo, hi = rd["km_low"], rd["km_high"]
            u = (hi - lo) / 4 if lo is not None and hi is not None and \
                math.isfinite(lo) and math.isfinite(hi) else None
            out.append(Reading(f"{what}: Kaplan-Meier median (censored at {rd['window']:g})",
                               rd["km_median"], u, paper, Tolerance("rel", 0.3), "tau0"))
            out.append(Reading(f"{what}: restricted mean up to {rd['window']:g}",
                               rd["restricted_mean"], None, paper, Tolerance("rel", 0.3),
                               "tau0"))
        return out
    return f


PAPER_TAU_C = {0.13: 1500.0, 0.16: 300.0}


def _gamma_c_ratio_readings(p):
    rows = _get(p, "crumpling").get("gamma_c_readings") or []
    fam = {(r.get("family"), r["reading"], r["threshold"]): r for r in rows if "family" in r}
    out = []
    for (f, reading, thr), r in sorted(fam.items(), key=lambda x: str(x[0])):
        if f != "regular":
            continue
        a = fam.get(("amorphous", reading, thr))
        if a is None or not r["gamma_c"] or not a["gamma_c"]:
            out.append(Reading(f"{reading}, tau_c threshold {thr}: regular / amorphous",
                               None, None, 1.2, Tolerance("abs", 0.1), "1 (ratio)"))
            continue
        ratio = r["gamma_c"] / a["gamma_c"]
        u = None
        if r.get("interval") and a.get("interval"):
            rel = np.hypot((r["high"] - r["low"]) / 4 / r["gamma_c"],
                           (a["high"] - a["low"]) / 4 / a["gamma_c"])
            u = ratio * rel
        note = "" if a["bracketed"] and r["bracketed"] else " (grid does not bracket 1/2)"
        out.append(Reading(f"{reading}, tau_c threshold {thr}: regular / amorphous{note}",
                           ratio, u, 1.2, Tolerance("abs", 0.1), "1 (ratio)"))
    return out


def _tau_c(gamma):
    def f(p):
        for c in _get(p, "crumpling")["collapse"]:
            if c["name"] == "regular_p7_q0" and abs(c["gamma"] - gamma) < 1e-9:
                med = c["median_tau_c"]
                lo, hi = c["ci_low"], c["ci_high"]
                u = None if lo is None or hi is None or not (math.isfinite(lo) and math.isfinite(
                    hi)) else (hi - lo) / 4
                return med, u, (f"(7,0), Kaplan-Meier median of {c['replicas']} replicas, "
                                f"{c['collapsed']} collapsed within {c['window']:g}")
        return None, None, "not run"
    return f


def _gamma_c_ratio(p):
    g = _get(p, "crumpling")["gamma_c"]
    if "regular" not in g or "amorphous" not in g:
        return None, None, ""
    bound = " (amorphous Gamma_c is an upper bound: the ratio is a lower bound)" if g[
        "amorphous"].get("upper_bound") else ""
    return g["regular"]["gamma_c"] / g["amorphous"]["gamma_c"], None, (
        f"Gamma_c regular {g['regular']['gamma_c']:.3g} / amorphous "
        f"{g['amorphous']['gamma_c']:.3g}{bound}")


def _critical_strain(family):
    def f(p):
        g = _get(p, "crumpling")["gamma_c"].get(family)
        if not g:
            return None, None, ""
        bound = " (an upper bound: the lowest Gamma tried)" if g.get("upper_bound") else ""
        return float(np.sqrt(1 / 6) * g["gamma_c"]), None, (
            f"sqrt(1/6) Gamma_c, Gamma_c = {g['gamma_c']:.3g}{bound}")
    return f


def _critical_strain_readings(family, paper):
    """sqrt(1/6) Gamma_c under each Gamma_c reading, and the rms bond strain measured from
    bond lengths (against the relaxed lengths) at the grid Gamma nearest Gamma_c."""
    def f(p):
        cp = _get(p, "crumpling")
        out, tol, unit = [], Tolerance("abs", 0.005), "1 (strain)"
        for r in cp.get("gamma_c_readings") or []:
            if r.get("family") == family and r["threshold"] == "0.5":
                gc = r["gamma_c"]
                out.append(Reading(f"sqrt(1/6) Gamma_c, Gamma_c from {r['reading']} (tau_c "
                                   "threshold 0.5)", None if gc is None else
                                   float(np.sqrt(1 / 6) * gc), None, paper, tol, unit))
        g = cp["gamma_c"].get(family, {}).get("gamma_c")
        rows = [c for c in cp["collapse"] if c["family"] == family
                and (c.get("rms_bond_strain") or {}).get("mean") is not None]
        if g is not None and rows:
            near = min({c["gamma"] for c in rows}, key=lambda x: abs(x - g))
            v = [c["rms_bond_strain"]["mean"] for c in rows if c["gamma"] == near]
            out.append(Reading(f"rms bond strain from bond lengths against the relaxed "
                               f"lengths, t >= 100 before collapse (R_g^2/R^2 < 0.5), "
                               f"Gamma = {near:g} (nearest "
                               f"Gamma_c = {g:.3g}), {len(v)} networks", float(np.mean(v)),
                               None, paper, tol, unit))
        else:
            out.append(Reading("rms bond strain from bond lengths (needs the frames "
                               "observable in the family's crumpling scenes)", None, None,
                               paper, tol, unit))
        return out
    return f


def _case(p, name, gamma, protocol="none"):
    for c in _get(p, "energy_ratio")["cases"]:
        if c["name"] == name and abs(c["gamma"] - gamma) < 1e-12 and \
                c.get("remove_momentum", "none") == protocol:
            return c
    return None


def _ratio(name, gamma):
    def f(p):
        c = _case(p, name, gamma)
        if c is None:
            return None, None, ""
        return c["late_ratio"], c["late_ratio_err"], (
            f"{name}, Gamma = {gamma:g}, <E_K>/<E_P - E_min> (no momentum removed)")
    return f


RATIO_TOL = Tolerance("abs", 0.01)


def _ratio_readings(name, gamma):
    """The late ratio against each equipartition reading, momentum removed, the raw
    ratio, the harmonic regime, and (amorphous) a stress-free network."""
    def f(p):
        c = _case(p, name, gamma)
        if c is None:
            return []
        u = "1 (ratio)"
        out = [Reading("same runs, against the equipartition value for no momentum removal "
                       "(V + 2)/(V - 2)", c["late_ratio"], c["late_ratio_err"],
                       c["predicted_equipartition"], RATIO_TOL, u, "equipartition, protocol"),
               Reading("same runs, against 1 + 2 K_rb/(E0 - K_rb) from each replica's "
                       "measured rigid-body kinetic energy", c["late_ratio"],
                       c["late_ratio_err"], c["predicted_from_rigid_body"], RATIO_TOL, u,
                       "per-replica harmonic prediction"),
               Reading("raw <E_K>/<E_P> (E_P with the energy stored in the relaxed network)",
                       c["late_ratio_raw"], c["late_ratio_err"], c["paper_prediction"],
                       RATIO_TOL, u, "paper")]
        nm = _case(p, name, gamma, "linear+angular")
        if nm is not None:
            out.append(Reading("linear and angular momentum removed, against 1 (harmonic)",
                               nm["late_ratio"], nm["late_ratio_err"],
                               nm["predicted_equipartition"], RATIO_TOL, u,
                               "equipartition, protocol"))
        own = sorted((x for x in _get(p, "energy_ratio")["cases"] if x["name"] == name
                      and x.get("remove_momentum", "none") == "none"), key=lambda x: x["gamma"])
        if own and own[0]["gamma"] < gamma:
            lo = own[0]
            out.append(Reading(f"harmonic regime: Gamma = {lo['gamma']:g}, against the "
                               "per-replica harmonic prediction", lo["late_ratio"],
                               lo["late_ratio_err"], lo["predicted_from_rigid_body"],
                               RATIO_TOL, u, "per-replica harmonic prediction"))
        if networks.family(c["network"]) == "amorphous" and not c["stress_free"]:
            sf = next((x for x in _get(p, "energy_ratio")["cases"]
                       if networks.family(x["network"]) == "amorphous" and x["stress_free"]
                       and abs(x["gamma"] - gamma) < 1e-12
                       and x.get("remove_momentum", "none") == "none"), None)
            if sf is not None:
                out.append(Reading(f"a stress-free amorphous network ({sf['name']}, V = "
                                   f"{sf['V']}), Gamma = {gamma:g}, against V/(V - 2)",
                                   sf["late_ratio"], sf["late_ratio_err"],
                                   sf["paper_prediction"], RATIO_TOL, u, "paper"))
        return out
    return f


def _strain_mean(rows, key="ratio_to_predicted"):
    v = np.array([r[key] for r in rows])
    return float(v.mean()), float(v.std() / np.sqrt(len(v))) if len(v) > 1 else None


def _strain_law(p):
    rows = [r for r in _get(p, "energy_ratio")["strain_law"] if r["gamma"] >= 0.01]
    m, u = _strain_mean(rows)
    return m, u, (f"mean measured/predicted over {len(rows)} runs with Gamma >= 0.01, "
                  "<dl^2> = 2 <E_P - E_min>/(k0 E)")


def _strain_readings(p):
    rows = _get(p, "energy_ratio")["strain_law"]
    tol, unit, out = Tolerance("abs", 0.05), "1 (ratio)", []
    for label, sel in (("every Gamma", rows),
                       ("Gamma < 0.01 (harmonic regime)", [r for r in rows if r["gamma"] < 0.01]),
                       ("stress-free networks, Gamma >= 0.01",
                        [r for r in rows if r["gamma"] >= 0.01 and r.get("stress_free")])):
        if sel:
            m, u = _strain_mean(sel)
            out.append(Reading(f"{label}: mean measured/predicted over {len(sel)} runs", m, u,
                               1.0, tol, unit))
    raw = [r for r in rows if r["gamma"] >= 0.01 and "mean_sq_strain_raw" in r]
    if raw:
        v = np.array([r["mean_sq_strain_raw"] / r["predicted"] for r in raw])
        out.append(Reading("raw: <dl^2> from E_P with the stored prestress energy, Gamma >= "
                           "0.01", float(v.mean()), float(v.std() / np.sqrt(len(v))), 1.0, tol,
                           unit))
    return out


def _vp(p):
    for c in _get(p, "speeds")["cases"]:
        if networks.family(c["network"]) == "regular" and abs(c["gamma"] - 0.1) < 1e-12:
            return c["v_p"], None, f"{c['name']}, Gamma = 0.1, v0 units"
    return None, None, ""


def _vp_readings(p):
    """Unit-free comparisons the paper's statements imply: v_p against its equipartition
    value from the disturbance energy, and regular against amorphous."""
    cases = [c for c in _get(p, "speeds")["cases"] if abs(c.get("gamma", -1) - 0.1) < 1e-12]
    out = []
    for c in cases:
        e = c.get("disturbance_energy_per_particle")
        if e:
            # half the disturbance energy kinetic: <v^2> = E0/V, v_p = sqrt(2 <v^2> / 3)
            ref = math.sqrt(2 * e / 3)
            out.append(Reading(f"{c['name']}, Gamma = 0.1: v_p / sqrt(2 E0 / 3V) (equipartition "
                               "of the disturbance energy, half kinetic)", c["v_p"] / ref, None,
                               1.0, Tolerance("rel", 0.05), "1 (ratio)", "equipartition"))
    reg = [c for c in cases if networks.family(c["network"]) == "regular"]
    am = [c for c in cases if networks.family(c["network"]) == "amorphous"]
    if reg and am:
        out.append(Reading(f"v_p regular / amorphous ({reg[0]['name']} / {am[0]['name']}), "
                           "Gamma = 0.1; paper 15.99 / 15.96", reg[0]["v_p"] / am[0]["v_p"],
                           None, 15.99 / 15.96, Tolerance("rel", 0.02), "1 (ratio)", "paper"))
    return out


def _relax_time_readings(product):
    def f(p):
        cases = _get(p, product)["cases"]
        out = []
        for key, label in (("gof_time", "the time after which a chi-square test against "
                                        "Maxwell-Boltzmann (v_p from the kinetic energy) "
                                        "rejects at 5% in at most 5% of the frames"),
                           ("noise_floor_time", "the time delta_f reaches its noise floor")):
            v = np.array([c[key] for c in cases if c.get(key) is not None], float)
            v = v[np.isfinite(v)]
            if len(v):
                out.append(Reading(f"{label}: median over {len(v)} cases", float(np.median(v)),
                                   float(v.std()), 1.0, Tolerance("log", 0.3), "tau0"))
            else:
                out.append(Reading(label, None, None, 1.0, Tolerance("log", 0.3), "tau0"))
        return out
    return f


def _relax_time(product):
    def f(p):
        v = np.array([c["relaxation_time"] for c in _get(p, product)["cases"]])
        return float(np.median(v)), float(v.std()), f"median (std) over {len(v)} cases"
    return f


def _energy_measured_at_paper_dt(p):
    rows = _get(p, "work_precision").get("paper_dt") or []
    if not rows:
        return _energy_at_paper_dt(p)
    r = max(rows, key=lambda r: r["max_rel_energy_error"])
    return r["max_rel_energy_error"], None, (
        f"measured: {r['name']}, Gamma = {r['gamma']:g}, dt = {r['dt']:g}, {r['steps']} steps, "
        "max|E(t) - E0|/(E0 - E_min)")


def _energy_readings(p):
    m, u, how = _energy_at_paper_dt(p)
    return [Reading(f"extrapolated: {how}", m, u, 1e-8, Tolerance("log", 1.0), "1 (relative)")]


def _energy_at_paper_dt(p):
    wp = _get(p, "work_precision")
    c = wp["fit"]["error_over_dt2_median"]
    lo, hi = min(r["dt"] for r in wp["rows"]), max(r["dt"] for r in wp["rows"])
    return c * 1e-8, None, (f"{c:.3g} dt^2 at dt = 1e-4, extrapolated from dt = {lo:g}-{hi:g} "
                            f"(slope {wp['slope']:.3f})")


CLAIMS = [
    Claim("V_and_f", "II, III A", "Caspar-Klug networks have V = 10T + 2 and f = 3V - 6 - E = 0",
          0.0, Tolerance("abs", 0.0), "shapes", _f_regular, kind="identity"),
    Claim("f_amorphous", "III A", "f = 0 for any closed triangulation (amorphous networks)",
          0.0, Tolerance("abs", 0.0), "shapes", _f_amorphous, kind="identity"),
    Claim("amorphous_stress_free", "III A", "all amorphous networks relax to stress-free "
          "polyhedra (max|l - l0| ~ 1e-10)", 1.0, Tolerance("abs", 0.0), "stress_free_study",
          _stress_free_fraction, "fraction of amorphous networks with max strain <= 1e-9"),
    Claim("max_strain_10_0", "III A", "(10,0) relaxes with max spring deformation ~1e-10 l0",
          1e-10, Tolerance("max", 9e-10), "shapes", _shape_value("regular_p10_q0", "max_strain")),
    Claim("max_strain_7_0", "III A", "(7,0) relaxes with max spring deformation ~1e-6 l0 at "
          "dl_c = 1e-7 and below at 1e-10", 1e-6, Tolerance("max", 0.0), "shapes",
          _shape_value("regular_p7_q0", "max_strain"),
          readings=_path_readings("max_strain", 1e-6, Tolerance("max", 0.0), "l0")),
    Claim("out_of_plane_7_0", "III A", "the largest deviation of (7,0) from its reference "
          "triangles is about 10% of l0", 0.10, Tolerance("abs", 0.03), "shapes",
          _shape_value("regular_p7_q0", "out_of_plane_max"),
          readings=_path_readings("out_of_plane_max", 0.10, Tolerance("abs", 0.03), "l0")),
    Claim("disclination_curvature", "III A", "the Gaussian curvature at each disclination of "
          "(7,0) is very close to pi/3", math.pi / 3, Tolerance("rel", 1e-3), "shapes",
          _disclination_curvature),
    Claim("total_curvature", "III A", "the curvature sums to 4 pi within 1.6e-3 %",
          1.6e-5, Tolerance("max", 0.0), "shapes", _total_curvature_dev),
    Claim("period_M", "III B", "the period of omega_M is 1.4 +- 0.1 for (7,q) and amorphous "
          "networks", 1.4, Tolerance("abs", 0.1), "spectra", _period_small_gamma,
          readings=_period_readings),
    Claim("omega_M_gamma", "III B", "omega_M is insensitive to Gamma (1e-6 to 0.2)", 1.0,
          Tolerance("abs", 0.1), "spectra", _period_gamma_ratio,
          readings=_gamma_ratio_readings),
    Claim("omega_M_regularity", "III B", "omega_M is independent of regularity", 1.0,
          Tolerance("abs", 0.1), "spectra", _period_regularity_ratio),
    Claim("omega_g", "III B", "breathing-mode frequency omega_g = 0.86 for (7,0)", 0.86,
          Tolerance("rel", 0.1), "spectra", _omega_g, readings=_omega_g_readings),
    Claim("tau_c_013", "III C", "collapse time of (7,0) at Gamma = 0.13 is about 1500",
          1500.0, Tolerance("rel", 0.3), "crumpling", _tau_c(0.13),
          readings=_tau_c_readings(0.13)),
    Claim("tau_c_016", "III C", "collapse time of (7,0) at Gamma = 0.16 is about 300", 300.0,
          Tolerance("rel", 0.3), "crumpling", _tau_c(0.16), readings=_tau_c_readings(0.16)),
    Claim("gamma_c_ratio", "III C", "Gamma_c of regular networks is 20% larger than of "
          "amorphous ones", 1.2, Tolerance("abs", 0.1), "crumpling", _gamma_c_ratio,
          readings=_gamma_c_ratio_readings),
    Claim("critical_strain_amorphous", "III C", "critical rms bond strain ~4% (amorphous)",
          0.04, Tolerance("abs", 0.005), "crumpling", _critical_strain("amorphous"),
          readings=_critical_strain_readings("amorphous", 0.04)),
    Claim("critical_strain_regular", "III C", "critical rms bond strain ~4.8% (regular)",
          0.048, Tolerance("abs", 0.005), "crumpling", _critical_strain("regular"),
          readings=_critical_strain_readings("regular", 0.048)),
    Claim("ek_ep_regular", "III C", "E_K/E_P -> V/(V - 2) at late times, (7,3), Gamma = 0.01",
          792 / 790, RATIO_TOL, "energy_ratio", _ratio("regular_p7_q3", 0.01),
          readings=_ratio_readings("regular_p7_q3", 0.01)),
    Claim("ek_ep_amorphous", "III C", "E_K/E_P -> V/(V - 2), amorphous V = 1000, Gamma = 0.1",
          1000 / 998, RATIO_TOL, "energy_ratio", _ratio("amorphous_n1000_s1", 0.1),
          readings=_ratio_readings("amorphous_n1000_s1", 0.1)),
    Claim("strain_law", "III C", "<dl^2>/l0^2 = (V/2E) Gamma^2 ~ Gamma^2/6", 1.0,
          Tolerance("abs", 0.05), "energy_ratio", _strain_law,
          "measured/predicted ratio", readings=_strain_readings),
    Claim("v_p", "III D", "v_p = 15.99 on (10,0) at Gamma = 0.1", 15.99, Tolerance("rel", 0.05),
          "speeds", _vp, "the paper states no unit for v_p",
          not_comparable="the paper's 15.99 has no unit, and no unit of this study (l0/tau0 "
          "at Gamma = 0.1 gives v_p ~ 0.06) makes it comparable; the readings compare the "
          "unit-free quantities its statements imply", readings=_vp_readings),
    Claim("relaxation_uniform", "III D", "the speed distribution relaxes to Maxwell-Boltzmann "
          "in about one tau0", 1.0, Tolerance("log", 0.3), "speeds", _relax_time("speeds"),
          readings=_relax_time_readings("speeds")),
    Claim("relaxation_gaussian", "Appendix", "Gaussian-speed starts also relax in about one "
          "tau0", 1.0, Tolerance("log", 0.3), "speeds_gaussian",
          _relax_time("speeds_gaussian"), readings=_relax_time_readings("speeds_gaussian")),
    Claim("energy_conservation", "II", "at dt = 1e-4 the relative energy variation is ~1e-8 "
          "(1e-6 %)", 1e-8, Tolerance("log", 1.0), "work_precision",
          _energy_measured_at_paper_dt, readings=_energy_readings),
]




UNITS = {
    "V_and_f": "count", "f_amorphous": "count", "amorphous_stress_free": "fraction",
    "max_strain_10_0": "l0", "max_strain_7_0": "l0", "out_of_plane_7_0": "l0",
    "disclination_curvature": "rad", "total_curvature": "1 (relative)",
    "period_M": "tau0", "omega_M_gamma": "1 (ratio)", "omega_M_regularity": "1 (ratio)",
    "omega_g": "1/tau0", "tau_c_013": "tau0", "tau_c_016": "tau0",
    "gamma_c_ratio": "1 (ratio)", "critical_strain_amorphous": "1 (strain)",
    "critical_strain_regular": "1 (strain)", "ek_ep_regular": "1 (ratio)",
    "ek_ep_amorphous": "1 (ratio)", "strain_law": "1 (ratio)", "v_p": "v0 = l0/tau0",
    "relaxation_uniform": "tau0", "relaxation_gaussian": "tau0",
    "energy_conservation": "1 (relative)",
}
"""The unit of each claim's paper value and measurement (l0, tau0 = sqrt(m/k0), v0 = l0/tau0)."""
