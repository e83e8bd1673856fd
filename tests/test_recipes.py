"""docs/architecture.md's "Add a network kind", "Add an observable" and "Add a stage"
recipes, walked in a copy of the project: only the files each recipe names are edited,
then one real Snakemake run (real LAMMPS) relaxes a network of the new kind, runs an NVE
job that records the new observable, and runs a job of the new stage. (The product and
claim recipes: tests/test_add_product_recipe.py.)"""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import snakemake

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]

# --- "Add a network kind": a bipyramid over an n-gon (V = n + 2, spherical topology) ---

BIPYRAMID = '''"""A bipyramid over a regular n-gon of unit edges (a recipe test)."""

from __future__ import annotations

import numpy as np

from .base import Mesh


def bipyramid(n: int) -> Mesh:
    """The n-gon of unit edges in the plane z = 0, its two apexes at unit distance from
    its corners where that is possible (n <= 5), else at height 1/2."""
    r = 1.0 / (2.0 * np.sin(np.pi / n))
    h = np.sqrt(max(1.0 - r * r, 0.25))
    phi = 2.0 * np.pi * np.arange(n) / n
    x = np.vstack([np.c_[r * np.cos(phi), r * np.sin(phi), np.zeros(n)],
                   [[0.0, 0.0, h], [0.0, 0.0, -h]]])
    ring = [(k, (k + 1) % n) for k in range(n)]
    bonds = sorted({tuple(sorted(b)) for b in ring} | {(k, n) for k in range(n)}
                   | {(k, n + 1) for k in range(n)})
    tri = [(i, j, n) for i, j in ring] + [(j, i, n + 1) for i, j in ring]
    return Mesh(x, np.array(bonds), np.array(tri), {"builder": "bipyramid", "n": n})
'''

KIND = '''        NetworkKind(
            kind="bipyramid", params={"n": 3}, prefixes=("n",),
            build=lambda s: __import__("springflow.mesh.bipyramid",
                                       fromlist=["bipyramid"]).bipyramid(s["n"]),
            size=lambda s: s["n"] + 2, label=lambda s: f"{s['n']}-gonal bipyramid",
            family="regular"),
'''

KIND_SCHEMA = '''        - if: {properties: {kind: {const: bipyramid}}}
          then:
            required: [n]
            additionalProperties: false
            properties:
              kind: {const: bipyramid}
              n: {type: integer, minimum: 3, description: corners of the bipyramid's base}
'''

# --- "Add an observable": the ensemble's total kinetic energy, obs.ke -> ke.txt ---

OBS_KE = """# Total kinetic energy of the ensemble every ${ke_every} steps (a recipe test).
compute         ke_total all ke
fix             ke all ave/time ${ke_every} 1 ${ke_every} c_ke_total &
                file ${prefix}ke.txt format " %.16e"
"""

KE_READER = '''    def ke(self) -> tuple[np.ndarray, np.ndarray]:
        """(t (T,), total kinetic energy of the ensemble (T,)), k0 l0^2 (obs.ke)."""
        a = np.loadtxt(self._checked(self["files"]["ke"]), comments="#", ndmin=2)
        return a[:, 0] * self["dt"], a[:, 1]

'''

# --- "Add a stage": the relaxed network's mean bond length ---

STAGE = '''"""The bond-length stage (a recipe test): the mean bond length of a relaxed network."""

from __future__ import annotations

import numpy as np

from ..io import write_json
from .files import read_relaxed


def bond_lengths_files(job) -> dict:
    d = read_relaxed(job.input["data"], job.input["relax"], job.config)[0]
    x, b = np.asarray(d.positions), np.asarray(d.bonds)
    length = np.linalg.norm(x[b[:, 1]] - x[b[:, 0]], axis=1)
    rec = {"network": job.wildcards["network"], "E": int(len(b)),
           "mean": float(length.mean()), "max_strain": float(np.abs(length - 1).max())}
    write_json(job.output["json"], rec)
    return rec
'''

STAGE_ENTRY = '''    Stage("bond_lengths", {"json": layout.BOND_LENGTHS}, "json",
          "springflow.stages.bond_lengths:bond_lengths_files",
          lambda config, **w: {"unit": "l0"}, inputs=_relaxed),
'''

STAGE_RULE = '''rule bond_lengths:
    input:
        unpack(stage_inputs("bond_lengths")),
    output:
        **stage_outputs("bond_lengths"),
    params:
        stage="bond_lengths",
        job=job_params("bond_lengths"),
    log:
        "logs/bond_lengths/{network}.log",
    benchmark:
        layout.BENCHMARKS["bond_lengths"]
    script:
        "../scripts/job.py"
'''

CONFIG = {"networks": {"ico": {"kind": "regular", "p": 1, "q": 0},
                       "bip": {"kind": "bipyramid", "n": 4}},
          "relaxation": {"dl_c": 1e-10},
          "shapes": {"networks": ["ico"]},
          "scenes": {"s": {"networks": ["ico"],
                           "disturbance": {"kind": "uniform", "gamma": [0.1]},
                           "replicas": 2, "duration": 2.0, "dt": 0.01,
                           "energy_tolerance": 1e-3,
                           "observables": {"energies": 0.1, "ke": 0.1}}}}
RELAX = "results/relaxed/bipyramid_n4/relax.json"
RUN = "results/s/regular_p1_q0/gamma0.1/run.json"
LENGTHS = "results/bond_lengths/bipyramid_n4/lengths.json"


def _sub(path: Path, pattern: str, replacement: str) -> None:
    """One edit at the place the recipe names (fails when that place has moved)."""
    text, n = re.subn(pattern, replacement, path.read_text(), count=1, flags=re.M)
    assert n == 1, f"{path}: {pattern!r} is not where the recipe says"
    path.write_text(text)


def _walk_network_kind(p: Path) -> None:
    (p / "springflow/mesh/bipyramid.py").write_text(BIPYRAMID)
    _sub(p / "springflow/networks.py", r"^(    \)\n\}\n)", lambda m: KIND + m.group(1))
    schema = p / "workflow/schemas/config.schema.yaml"
    _sub(schema, r"kind: \{enum: \[regular, flatfaced, blended, amorphous, stressfree\]",
         "kind: {enum: [regular, flatfaced, blended, amorphous, stressfree, bipyramid]")
    _sub(schema, r"^(      allOf:\n)", lambda m: m.group(1) + KIND_SCHEMA)


def _walk_observable(p: Path) -> None:
    (p / "lammps_inputs/obs.ke").write_text(OBS_KE)
    nve = p / "lammps_inputs/in.nve"
    _sub(nve, r"^(variable        speeds_cadence.*\n)",
         lambda m: m.group(1) + "variable        ke_every        index 0\n")
    _sub(nve, r'^(if "\$\{speeds_cadence\} > 0.*\n)',
         lambda m: m.group(1) + 'if "${ke_every} > 0" then "include ${inputs}/obs.ke"\n')
    _sub(p / "springflow/lammps/observables.py", r"^(\)\}\n)",
         lambda m: '    Observable("ke", "obs.ke", "ke_every", ("ke.txt",), "ke"),\n'
         + m.group(1))
    _sub(p / "springflow/simulate.py", r'^(        "energies_every": obs\.get\("energies", 0\),)',
         lambda m: m.group(1) + ' "ke_every": obs.get("ke", 0),')
    _sub(p / "workflow/schemas/config.schema.yaml", r"^(            energies: \{type: number.*\n)",
         lambda m: m.group(1) + "            ke: {type: number, exclusiveMinimum: 0}\n")
    _sub(p / "springflow/records.py", r"^(    def has\(self)", lambda m: KE_READER + m.group(1))


def _walk_stage(p: Path) -> None:
    _sub(p / "springflow/layout.py", r'^(FIGURE = )',
         lambda m: 'BOND_LENGTHS = "results/bond_lengths/{network}/lengths.json"\n'
         + m.group(1))
    _sub(p / "springflow/layout.py", r'^(    "product": "results/benchmarks/products)',
         lambda m: '    "bond_lengths": "results/benchmarks/bond_lengths/{network}.tsv",\n'
         + m.group(1))
    (p / "springflow/stages/bond_lengths.py").write_text(STAGE)
    _sub(p / "springflow/pipeline.py", r'^(    Stage\("report",)',
         lambda m: STAGE_ENTRY + m.group(1))
    (p / "workflow/rules/bond_lengths.smk").write_text(STAGE_RULE)
    _sub(p / "Snakefile", r'^(include: "workflow/rules/report.smk"\n)',
         lambda m: m.group(1) + 'include: "workflow/rules/bond_lengths.smk"\n')


@pytest.fixture(scope="module")
def walked(tmp_path_factory, root):
    """A copy of the project with the three recipes walked, run once on CONFIG."""
    tmp = tmp_path_factory.mktemp("recipes3")
    project = tmp / "project"
    for part in ("springflow", "workflow", "lammps_inputs"):
        shutil.copytree(root / part, project / part,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    shutil.copy(root / "Snakefile", project / "Snakefile")
    _walk_network_kind(project)
    _walk_observable(project)
    _walk_stage(project)
    work = tmp / "work"
    work.mkdir()
    (work / "config.yaml").write_text(yaml.safe_dump(CONFIG))
    env = {**os.environ, "PYTHONPATH": str(project)}
    proc = snakemake(work, project, RELAX, RUN, LENGTHS, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return project, work, env


def _in_copy(env, work, code: str) -> str:
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=env, cwd=work)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


def test_the_add_a_network_kind_recipe_relaxes_a_network_of_the_new_kind(walked):
    project, work, env = walked
    rec = json.loads((work / RELAX).read_text())
    assert rec["network"] == {"name": "bipyramid_n4", "kind": "bipyramid", "n": 4}
    assert (rec["V"], rec["E"], rec["F"]) == (6, 12, 8)  # the octahedron
    assert rec["reached_dl_c"] and rec["stress_free"], rec["max_strain"]


def test_the_add_an_observable_recipe_records_it_beside_the_energies(walked):
    """The new observable's file is a declared output of the NVE job and its manifest
    lists it; read through the new reader it is the sum over replicas of the per-replica
    E_K of energies.txt at every sample (both measured by LAMMPS in the same run)."""
    project, work, env = walked
    run = json.loads((work / RUN).read_text())
    assert run["files"]["ke"].endswith("lammps/ke.txt")
    manifest = json.loads((work / (RUN + ".sha256")).read_text())
    assert "lammps/ke.txt" in manifest["files"]
    out = _in_copy(env, work, f"""
import json, numpy as np
from springflow.records import load
r = load({RUN!r})
t, ke = r.ke()
te, ek, ep = r.energies()
print(json.dumps({{"t": t.tolist(), "te": te.tolist(), "ke": ke.tolist(),
                   "ek": ek.sum(axis=1).tolist()}}))
""")
    d = json.loads(out)
    assert len(d["t"]) == 21 and d["t"] == d["te"]  # t = 0, 0.1, ..., 2
    assert np.allclose(d["ke"], d["ek"], rtol=1e-12, atol=0)


def test_the_add_a_stage_recipe_runs_a_job_of_the_new_stage(walked):
    """The new stage's job ran through the one job runner: its record, its manifest with
    the stage's identity and its input's manifest, a checked read under the config, and
    verify over the whole tree."""
    project, work, env = walked
    rec = json.loads((work / LENGTHS).read_text())
    assert rec["network"] == "bipyramid_n4" and rec["E"] == 12
    assert abs(rec["mean"] - 1.0) < 1e-6 and rec["max_strain"] < 1e-6
    manifest = json.loads((work / (LENGTHS + ".sha256")).read_text())
    assert manifest["identity"]["stage"] == "bond_lengths"
    assert manifest["identity"]["network"] == "bipyramid_n4"
    assert any(k.endswith("relaxed/bipyramid_n4/relax.json.sha256") for k in manifest["inputs"])
    _in_copy(env, work, f"""
import yaml
from springflow.config import merged_config
from springflow.integrity import read_json
read_json({LENGTHS!r}, merged_config("config.yaml"))
""")
    proc = subprocess.run([sys.executable, "-m", "springflow.verify", str(work)],
                          capture_output=True, text=True, env=env, cwd=work)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
