"""Scenes: which networks a dynamics scene runs, with which disturbances and observables."""

from __future__ import annotations


def _fmt(x: float) -> str:
    """A value in a case label: 12 significant digits (labels of values closer than that
    would collide and are refused by :func:`scene_cases`)."""
    return f"{float(x):.12g}"


def scene_cases(scene: dict) -> dict[str, dict]:
    """{case label: disturbance spec} of one scene.

    uniform: one case per ``gamma`` (label ``gamma0.1``); gaussian: one per (mu,
    sigma = sigma_over_mu * mu) (label ``mu0.1_sigma0.01``); breathing: one per
    ``amplitude`` (label ``breathe0.01``).
    """
    d = scene["disturbance"]
    kind = d["kind"]
    if kind == "uniform":
        cases = [(f"gamma{_fmt(g)}", {"kind": "uniform", "gamma": float(g)})
                 for g in d["gamma"]]
    elif kind == "gaussian":
        cases = [(f"mu{_fmt(mu)}_sigma{_fmt(r * mu)}",
                  {"kind": "gaussian", "mu": float(mu), "sigma": float(r * mu)})
                 for mu in d["mu"] for r in d["sigma_over_mu"]]
    elif kind == "breathing":
        cases = [(f"breathe{_fmt(a)}", {"kind": "breathing", "amplitude": float(a)})
                 for a in d["amplitude"]]
    else:
        raise ValueError(f"disturbance kind must be uniform, gaussian or breathing, "
                         f"got {kind!r}")
    out: dict[str, dict] = {}
    for label, spec in cases:
        if label in out:
            raise ValueError(f"disturbance values {out[label]} and {spec} share the case "
                             f"label {label!r} (they agree to 12 significant digits): "
                             "give values that differ, or one of them")
        out[label] = spec
    return out


def scene_jobs(config: dict) -> list[tuple[str, str, str]]:
    """Every (scene, network, case) the configured scenes ask for."""
    out = []
    for name, sc in (config.get("scenes") or {}).items():
        for net in sc["networks"]:
            for case in scene_cases(sc):
                out.append((name, net, case))
    return out


def cadence_steps(every_tau0: float, dt: float) -> int:
    """An output cadence in tau0 as a whole number of steps (at least 1)."""
    return max(1, int(round(float(every_tau0) / float(dt))))


def job_params(scene: dict, case: str) -> dict:
    """What one (scene, case) job depends on: the scene's settings with its disturbance
    list replaced by this case's disturbance and without its list of networks, so adding a
    value or a network leaves the parameters of the existing jobs, and hence their
    results, untouched. A scene without ``dt`` has its dt chosen by the job
    (:func:`springflow.stages.scene_timestep`)."""
    out = {k: v for k, v in scene.items() if k not in ("disturbance", "networks")}
    out["disturbance"] = scene_cases(scene)[case]
    return out
