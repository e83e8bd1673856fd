"""Scenes: which networks a dynamics scene runs, with which disturbances and observables."""

from __future__ import annotations

from . import disturbances


def scene_cases(scene: dict) -> dict[str, dict]:
    """{case label: disturbance spec} of one scene: one case per value of its disturbance
    block, labelled by :mod:`springflow.disturbances` (``gamma0.1``, ``mu0.1_sigma0.01``,
    ``breathe0.01``)."""
    cases = disturbances.cases(scene["disturbance"])
    out: dict[str, dict] = {}
    for label, spec in cases:
        if label in out:
            raise ValueError(f"disturbance values {out[label]} and {spec} share the case "
                             f"label {label!r} (they agree to 12 significant digits): "
                             "give values that differ, or one of them")
        out[label] = spec
    return out


def case_seed(seed: int, network: str, case: str) -> int:
    """The seed of one (network, case) of a scene with ``seed``: every case of a scene
    draws its own velocities (4416eec drew one set per scene and scaled it by Gamma, so
    harmonic runs at two Gamma were scaled copies of one trajectory). Scenes with the same
    seed share a (network, case)'s start, as a dt check must (its pairs are the same
    starts at two dt). Stable across machines: SHA-256 of "seed/network/case", 62 bits."""
    import hashlib

    digest = hashlib.sha256(f"{int(seed)}/{network}/{case}".encode()).digest()
    return int.from_bytes(digest[:8], "little") >> 2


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
