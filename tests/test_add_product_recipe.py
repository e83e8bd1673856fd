"""docs/architecture.md's "Add a product" and "Add a claim" recipes, walked on a toy product
and a claim over its table of readings: in a copy of the project, only the files the recipes
name are edited, and real Snakemake (real LAMMPS for the relaxation it reads) makes the
product, its results-page section, its config check, its replica counts in the report and
the new claim's verdict."""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import snakemake

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]

TOY = '''"""Product ``toy``: the residual strain of one relaxed network (a recipe test)."""

from __future__ import annotations

from .. import layout, networks
from .base import Product, need_scenes
from .page import table
from .tables.toy import readings  # noqa: F401

NAME = "toy"
CATEGORY = "Geometry"
CAPTION = "Residual strain of one relaxed network (a toy product)."
PAPER: dict = {}
REPLICA_ROWS = "rows"


def inputs(config):
    name = networks.canonical(config["toy"]["network"], config)
    return {"relax": layout.relaxed_files([name], "relax.json")}


def options(config):
    return {"scale": float(config["toy"].get("scale", 1.0))}


def check(config):
    from ..config import resolve_all

    if config.get("toy"):
        resolve_all("toy.network", [config["toy"]["network"]], config)
        need_scenes(config, "toy.scenes", config["toy"].get("scenes", []), ["uniform"],
                    "energies")


def measure(records, options):
    rows = [{"name": r["network"]["name"], "max_strain": r["max_strain"] * options["scale"],
             "replicas": 1} for r in records["relax"]]
    return {"product": NAME, "rows": rows}


def plot(result):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.bar(range(len(result["rows"])), [r["max_strain"] for r in result["rows"]])
    ax.set(ylabel="max strain")
    return fig


def page(data):
    return ["## Toy (`toy`)", "", *table(["network", "max strain"],
                                          [[r["name"], r["max_strain"]]
                                           for r in data["rows"]])]


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, readings=readings,
                  check=check, page=page, replica_rows=REPLICA_ROWS, paper=PAPER)
'''

TOY_TABLE = '''"""The toy product's readings: the scaled residual strain of each network."""

from . import collect, row


def strain(data, products):
    return [row("toy_strain", "scaled", r["max_strain"], None, f"{r['name']}: scaled max strain",
                network=r["name"], setup="paper") for r in data["rows"]]


def readings(data, products):
    return collect(data, products, (strain,))
'''

TOY_CLAIM = """    Claim("toy_strain", "III A", "the toy's scaled strain is as small as 1e-6", 1e-6,
          "1 (strain)", band("as small as", 1e-6), "toy",
          select("toy_strain", "scaled", network={"kind": "regular", "p": 1, "q": 0}),
          words="as small as", kind="convergence"),
]
"""

SCHEMA_SECTION = """  toy:
    type: object
    additionalProperties: false
    required: [network]
    properties:
      network: {type: string}
      scale: {type: number}
      scenes: {type: array, items: {type: string}}
"""

CONFIG = {"networks": {"ico": {"kind": "regular", "p": 1, "q": 0}},
          "relaxation": {"dl_c": 1e-10},
          "shapes": {"networks": ["ico"]},
          "toy": {"network": "ico", "scale": 2.0}}


def _copy_project(root: Path, dest: Path) -> Path:
    for part in ("springflow", "workflow", "lammps_inputs"):
        shutil.copytree(root / part, dest / part,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    shutil.copy(root / "Snakefile", dest / "Snakefile")
    return dest


def _walk_recipe(project: Path) -> None:
    """The recipe's three steps, nothing else."""
    (project / "springflow/products/toy.py").write_text(TOY)
    init = project / "springflow/products/__init__.py"
    text = init.read_text()
    text, n = re.subn(r"from \. import \(\n", "from . import (\n    toy,\n", text, count=1)
    assert n == 1
    text, n = re.subn(r"stability\.PRODUCT\)\}", "stability.PRODUCT, toy.PRODUCT)}", text,
                      count=1)
    assert n == 1, "the registry's tuple is not where the recipe says"
    init.write_text(text)
    schema = project / "workflow/schemas/config.schema.yaml"
    text = schema.read_text()
    assert "\nproperties:\n" in text
    schema.write_text(text.replace("\nproperties:\n", "\nproperties:\n" + SCHEMA_SECTION, 1))


def _walk_claim_recipe(project: Path) -> None:
    """The claim recipe's steps: the reading's row in the product's table module, one
    Claim record in a section module; nothing else."""
    (project / "springflow/products/tables/toy.py").write_text(TOY_TABLE)
    section = project / "springflow/report/claims/geometry.py"
    text = section.read_text()
    assert text.rstrip().endswith("]"), "the section's CLAIMS list is not where the recipe says"
    section.write_text(text.rstrip()[:-1] + TOY_CLAIM)


def _run(project: Path, work: Path, *args, config=CONFIG):
    (work / "config.yaml").write_text(yaml.safe_dump(config))
    env = {**os.environ, "PYTHONPATH": str(project)}
    return snakemake(work, project, *args, env=env)


@pytest.fixture(scope="module")
def toy(tmp_path_factory, root):
    """A copy of the project with both recipes walked, and its work folder."""
    tmp_path = tmp_path_factory.mktemp("recipes")
    project = _copy_project(root, tmp_path / "project")
    _walk_recipe(project)
    _walk_claim_recipe(project)
    work = tmp_path / "work"
    work.mkdir()
    return project, work


def test_the_add_a_product_recipe_makes_a_toy_product(toy):
    project, work = toy
    env = {**os.environ, "PYTHONPATH": str(project)}
    where = subprocess.run([sys.executable, "-c", "import springflow; print(springflow.__file__)"],
                           capture_output=True, text=True, env=env, cwd=work)
    assert where.stdout.startswith(str(project)), where.stdout  # the copy, not the checkout

    # its config check runs at parse time (dry run), naming the key
    bad = {**CONFIG, "toy": {"network": "ico", "scenes": ["nowhere"]}}
    proc = _run(project, work, "-n", config=bad)
    assert proc.returncode != 0
    assert "toy.scenes: scene 'nowhere' is not defined under scenes" in \
        proc.stdout + proc.stderr

    proc = _run(project, work)
    assert proc.returncode == 0, proc.stderr[-3000:]
    fig = work / "results" / "figures"
    for ext in ("png", "pdf", "json"):
        assert (fig / f"toy.{ext}").stat().st_size > 0
    toy = json.loads((fig / "toy.json").read_text())
    relax = json.loads((work / "results/relaxed/regular_p1_q0/relax.json").read_text())
    assert toy["rows"] == [{"name": "regular_p1_q0", "max_strain": 2.0 * relax["max_strain"],
                            "replicas": 1}]
    assert toy["provenance"]["config_hash"]
    rep = json.loads((work / "results/report/reproduction.json").read_text())
    assert rep["replicas"]["toy"] == {"min": 1, "max": 1, "runs": 1}
    assert "results/figures/toy.json" in rep["products"].values() or \
        any(str(v).endswith("toy.json") for v in rep["products"].values())
    page = subprocess.run([sys.executable, "-m", "springflow.results_page", str(work)],
                          capture_output=True, text=True, env=env, cwd=work)
    assert page.returncode == 0, page.stderr
    assert "## Toy (`toy`)" in page.stdout and "regular_p1_q0" in page.stdout


def test_the_add_a_claim_recipe_judges_a_claim_on_the_products_table(toy):
    """The claim selects the toy product's row: its measured value is the product's own
    number, its verdict the equivalence rule on it, and its selector is in the report."""
    project, work = toy
    if not (work / "results/report/reproduction.json").is_file():
        assert _run(project, work).returncode == 0
    rep = json.loads((work / "results/report/reproduction.json").read_text())
    toy_json = json.loads((work / "results/figures/toy.json").read_text())
    claim = next(c for c in rep["claims"] if c["id"] == "toy_strain")
    assert claim["measured_value"] == toy_json["rows"][0]["max_strain"]
    assert claim["kind"] == "convergence" and claim["verdict"] == "agrees"
    assert claim["selects"]["primary"] == [{"observable": "toy_strain", "statistic": "scaled",
                                            "network": "regular_p1_q0"}]
    assert any(r["product"] == "toy" and r["observable"] == "toy_strain"
               for r in rep["readings"])
