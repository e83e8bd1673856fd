"""Config checks that the shared config check and the products' own checks both use (the
products import them from here, so that the products never import :mod:`springflow.config`,
which loops over the product registry)."""

from __future__ import annotations

import re

from . import networks


def resolve_all(key: str, names, config: dict) -> None:
    """Every name resolves, and no two name one network (an alias and its canonical name,
    two spellings of one canonical name)."""
    seen: dict[str, str] = {}
    for name in names:
        try:
            canon = networks.canonical(name, config)
        except networks.NetworkError as exc:
            raise ValueError(f"{key}: {exc}") from None
        if canon in seen:
            raise ValueError(f"{key}: {seen[canon]!r} and {name!r} are one network ({canon}); "
                             "list it once")
        seen[canon] = name


NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")
"""A network or scene name (a directory of the results tree): the whole name, so that a
trailing newline or space, which the schema's pattern lets through, is refused."""
MIN_THERMO_ROWS = 10
"""A run's energy check needs at least this many thermo rows (a cadence as long as the run
leaves only its two ends)."""


def check_names(config: dict) -> None:
    """Network and scene names are whole words of letters, digits, ``_ . -``."""
    from .layout import reserved_folders

    for section_name in ("networks", "scenes"):
        for name in config.get(section_name) or {}:
            if not NAME.fullmatch(str(name)):
                raise ValueError(f"{section_name}.{name!r}: a name must be letters, digits, "
                                 "'_', '.' and '-' only (it names a directory of the "
                                 "results), starting with a letter or digit")
    taken = reserved_folders()
    for name in config.get("scenes") or {}:
        if str(name) in taken:
            raise ValueError(f"scenes.{name}: this name is taken by the folder results/{name}/ "
                             f"of the workflow's own files (reserved: "
                             f"{', '.join(sorted(taken))}); rename the scene")


def check_thermo(where: str, every, duration: float) -> None:
    """A thermo cadence leaves at least :data:`MIN_THERMO_ROWS` rows in the run."""
    if every is not None and float(every) * MIN_THERMO_ROWS > float(duration):
        raise ValueError(f"{where}.thermo_every = {every} leaves fewer than "
                         f"{MIN_THERMO_ROWS} thermo rows in the duration {duration} "
                         "(the energy check would see only the run's ends); make it at most "
                         f"{float(duration) / MIN_THERMO_ROWS:g}")
