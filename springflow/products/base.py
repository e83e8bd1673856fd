"""What a product is (:class:`Product`), and the one runner that makes any of them.

A product lives in a module of :mod:`springflow.products` that owns all of it and ends
with its :class:`Product`: its name, category and caption, what it reads (``inputs``),
its options, ``measure`` (records in, numbers out, no files) and ``plot``, and the
optional hooks the shared code calls, each declared (None: the product has none). Its
definitions and the paper's values stay in its module as data.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from .. import records as rec
from ..io import write_json


@dataclass(frozen=True)
class Product:
    """One product of the workflow (as MDAnalysis's ``AnalysisBase`` or freud's compute
    classes declare what a subclass provides).

    Attributes
    ----------
    name : its name (its files are ``results/figures/<name>.*``)
    category : its section of the Snakemake report
    caption : its caption there
    inputs : ``(config) -> {group: [paths]}``, the stage outputs it reads
        (:mod:`springflow.layout` paths)
    options : ``(config) -> dict``, the plain parameters it needs (defaults filled in)
    measure : ``(records, options) -> dict``: records in (:mod:`springflow.records`,
        grouped as in ``inputs``), numbers out, no files; keys starting with ``_`` hold
        what only the figure needs and are not written to the JSON
    plot : ``(result) -> Figure``
    readings : ``(data, products) -> [row]``, its table of readings from its JSON alone
        (:mod:`springflow.products.tables`), the numbers the report's claims select
    check : ``(config) -> None``, its cross-key config checks (raise naming the key)
    page : ``(data) -> [markdown lines]``, its section of the results page
    extra_networks : ``(config) -> [names]``, networks it builds beyond the scenes'
    enabled : ``(config) -> bool``, whether the config asks for it (default: its
        ``config`` section is set)
    relax_path_spec : ``(config, label) -> dict | None``, the relaxation path of a label
    config : the config section that enables it (default: ``name``)
    replica_rows : the key of its JSON's rows that count replicas (the report's counts)
    paper : the paper's values it is compared with, as data
    """

    name: str
    category: str
    caption: str
    inputs: Callable[[dict], dict]
    options: Callable[[dict], dict]
    measure: Callable[[dict, dict], dict]
    plot: Callable
    readings: Callable | None = None
    check: Callable[[dict], None] | None = None
    page: Callable[[dict], list] | None = None
    extra_networks: Callable[[dict], list] | None = None
    enabled: Callable[[dict], bool] | None = None
    relax_path_spec: Callable[[dict, str], dict | None] | None = None
    config: str | None = None
    replica_rows: str | None = None
    paper: dict = field(default_factory=dict)


def enabled(product: Product, config: dict) -> bool:
    """Whether the config asks for ``product``."""
    if product.enabled is not None:
        return bool(product.enabled(config))
    return bool(config.get(product.config or product.name))


def public(result: dict) -> dict:
    """The part of a measured result that goes to the product's JSON."""
    return {k: v for k, v in result.items() if not k.startswith("_")}


def figure(product: Product, result: dict):
    """The product's figure, its panels lettered (a), (b), ... and empty panels removed,
    its legends moved off the data (:func:`springflow.plotting.legends.settle_legends`)."""
    from ..plotting import panel_letters
    from ..plotting.legends import settle_legends

    fig = product.plot(result)
    panel_letters(fig)
    settle_legends(fig)
    return fig


def internal_names(config: dict | None) -> set[str]:
    """The names the config and the results' paths give its networks (never drawn)."""
    from .. import networks

    nets = (config or {}).get("networks") or {}
    return set(nets) | {networks.canonical(n, config) for n in nets}


def caption_text(product: Product, fig) -> str:
    """The product's caption file: its caption, then one line per panel. Plain text
    that reads as markdown and as reStructuredText (the Snakemake report renders it)."""
    from ..plotting import panel_captions

    lines = [product.caption, ""]
    lines += [f"- **{letter}** {text}" for letter, text in panel_captions(fig)]
    return "\n".join(lines) + "\n"


def make(product: Product, inputs: dict[str, list[str]], options: dict, png: str,
         pdf: str, out_json: str, config: dict | None = None,
         caption: str | None = None) -> dict:
    """Read the records, measure, plot, and write ``png``, ``pdf``, ``out_json`` and the
    per-panel ``caption`` (each atomically, the JSON with the provenance block of
    ``config`` and the figure's review, :func:`springflow.plotting.review.review`).
    Returns the JSON part of the result. The workflow's job (:func:`make_job`) adds the
    manifest."""
    from ..io import write_text
    from ..plotting import save_figure
    from ..plotting.review import review
    from ..provenance import keep_config, lammps_versions, provenance

    records = rec.load_all(inputs, config)
    result = product.measure(records, options)
    fig = figure(product, result)
    faults = review(fig, internal_names(config))
    caption = caption or str(Path(png).with_suffix(".caption.md"))
    write_text(caption, caption_text(product, fig))
    save_figure(fig, png, pdf)
    data = {**public(result), "figure_review": faults,
            "provenance": provenance(config, lammps_versions(records))}
    if config is not None:
        keep_config(config)
    write_json(out_json, data)
    return data


def make_job(job) -> dict:
    """The workflow job of a product (:mod:`springflow.stages.job`): its inputs the job's
    ({group: [paths]}, as the product declares them), its options the job's parameters."""
    from . import PRODUCTS

    product = PRODUCTS[job.wildcards["product"]]
    inputs = {k: [v] if isinstance(v, str) else list(v) for k, v in job.named().items()}
    out = job.output
    return make(product, inputs, job.params, out["png"], out["pdf"], out["json"],
                config=job.config, caption=out["caption"])


def prestress_comparison(rows: list[dict], value: str, match: tuple[str, ...] = ("gamma",),
                         err: str | None = None) -> dict:
    """The effect of prestress on ``value``: a stress-free and a strained amorphous network
    of the same V (the largest V among ``rows`` that has both), compared case by case.

    Networks of different V are never compared (that would mix prestress with size).
    Each row needs ``network`` (spec), ``name``, ``V``, ``stress_free``, ``max_strain``
    and the ``match`` keys.
    """
    import math

    from .. import networks

    amorph = [r for r in rows if networks.family(r["network"]) == "amorphous"]
    both = sorted({r["V"] for r in amorph if r["stress_free"]}
                  & {r["V"] for r in amorph if not r["stress_free"]})
    if not both:
        return {"V": None, "note": "no V has both a stress-free and a strained amorphous "
                                   "network here: prestress is not separated"}
    V = both[-1]
    free = [r for r in amorph if r["V"] == V and r["stress_free"]]
    strained = [r for r in amorph if r["V"] == V and not r["stress_free"]]
    a_name, b_name = free[0]["name"], strained[0]["name"]
    out = []
    for a in (r for r in free if r["name"] == a_name):
        b = next((r for r in strained if r["name"] == b_name
                  and all(r[k] == a[k] for k in match)), None)
        if b is None or not all(isinstance(x, (int, float)) and math.isfinite(x)
                                for x in (a[value], b[value])):
            continue  # not measured on one side (e.g. no median inside the window)
        row = {**{k: a[k] for k in match}, "stress_free": a[value], "strained": b[value],
               "difference": b[value] - a[value],
               "relative": (b[value] - a[value]) / a[value] if a[value] else None}
        if err and a.get(err) is not None and b.get(err) is not None:
            e = (a[err] ** 2 + b[err] ** 2) ** 0.5
            row.update(err=e, sigmas=row["difference"] / e if e > 0 else None)
        out.append(row)
    sig = [abs(c["sigmas"]) for c in out if c.get("sigmas") is not None]
    rel = [abs(c["relative"]) for c in out if c.get("relative") is not None]
    effect = (f"{value}: strained minus stress-free differs by up to {max(rel):.1%}"
              if rel else f"{value}: no matching cases")
    if sig:
        effect += f" ({max(sig):.1f} sigma at most; {sum(s > 3 for s in sig)} of {len(sig)} " \
                  "cases beyond 3 sigma)"
    return {"V": V, "stress_free_network": a_name, "strained_network": b_name,
            "strained_max_strain": strained[0]["max_strain"], "observable": value,
            "comparisons": out, "effect": effect}


def need_scenes(config: dict, where: str, names, kinds, observable) -> None:
    """Every scene of ``names`` (the value of config key ``where``) is defined, uses a
    disturbance of one of ``kinds`` (:mod:`springflow.disturbances`) and records
    ``observable`` (a name or several, one of which suffices); ValueError naming the key."""
    from .. import disturbances

    for k in kinds:
        disturbances.kind_of({"kind": k})  # a product asking for an unregistered kind
    scenes = config.get("scenes") or {}
    for n in names:
        if n not in scenes:
            raise ValueError(f"{where}: scene {n!r} is not defined under scenes "
                             f"(defined: {sorted(scenes)})")
        if scenes[n]["disturbance"]["kind"] not in kinds:
            raise ValueError(f"{where}: scene {n!r} must use a {' or '.join(kinds)} "
                             "disturbance")
        wanted = (observable,) if isinstance(observable, str) else tuple(observable)
        if not any(o in scenes[n]["observables"] for o in wanted):
            raise ValueError(f"{where}: scene {n!r} must list the "
                             f"{' or '.join(repr(o) for o in wanted)} observable")


def check(product: Product, config: dict) -> None:
    """The product's own config checks (its ``check(config)``), if it has any."""
    if product.check is not None:
        product.check(config)


def networks_of(product: Product, config: dict) -> list[str]:
    """The networks the product builds beyond the scenes' (its ``extra_networks(config)``)."""
    return [] if product.extra_networks is None else list(product.extra_networks(config))


def replica_counts(product: Product, data: dict) -> dict | None:
    """{min, max, runs} of the replicas behind a product's statistical rows (the rows under
    its ``replica_rows`` key), or None."""
    key = product.replica_rows
    rows = (data or {}).get(key) or [] if key else []
    reps = [r["replicas"] for r in rows if "replicas" in r]
    return {"min": min(reps), "max": max(reps), "runs": len(reps)} if reps else None


def page_section(product: Product, data: dict) -> list[str]:
    """The product's section of the results page (its ``page(data)``: markdown lines)."""
    return [] if product.page is None else list(product.page(data))
