"""The package's two wings: the library (networks, LAMMPS, relaxation, dynamics, analysis,
numerical experiments: importable without Snakemake) and the workflow (config, layout,
stages, integrity, records, products, plotting, report, tools), as docs/architecture.md
lists them. No library module imports a workflow module, at the top or inside a function."""

import ast
import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).parents[1] / "springflow"

LIBRARY = {"mesh", "networks", "disturbances", "lammps", "relax", "minimize", "simulate",
           "dynamics", "analysis", "stability", "trajectory", "numerics", "search",
           "continuation", "io", "defaults", "costs"}
"""The library wing: springflow.<name> (a module or a package)."""


def _module(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> set[str]:
    """The springflow modules ``path`` imports anywhere in its code."""
    mod = _module(path)
    package = mod if path.name == "__init__.py" else mod.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            base = package.split(".")[:len(package.split(".")) - max(node.level - 1, 0)]
            name = ".".join(base + [node.module or ""]).rstrip(".") if node.level else \
                node.module or ""
            if name.startswith("springflow"):
                out |= {name} | {f"{name}.{a.name}" for a in node.names}
        elif isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.startswith("springflow")}
    return out


def _wing_of(module: str) -> str | None:
    parts = module.split(".")
    if len(parts) < 2 or not ((PACKAGE / parts[1]).is_dir()
                              or (PACKAGE / f"{parts[1]}.py").is_file()):
        return None  # the package itself, or a name imported from it
    return "library" if parts[1] in LIBRARY else "workflow"


def test_every_library_name_is_a_module_of_the_package():
    assert all((PACKAGE / n).is_dir() or (PACKAGE / f"{n}.py").is_file() for n in LIBRARY)


def test_no_library_module_imports_the_workflow():
    bad = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if _wing_of(_module(path)) != "library":
            continue
        bad += [f"{_module(path)} -> {m}" for m in sorted(_imports(path))
                if _wing_of(m) == "workflow"]
    assert not bad, bad


def test_the_library_imports_without_snakemake():
    modules = sorted(_module(p) for p in PACKAGE.rglob("*.py")
                     if _wing_of(_module(p)) == "library")
    code = ("import sys\n" + "".join(f"import {m}\n" for m in modules)
            + "print(sorted(m for m in sys.modules if m.split('.')[0] == 'snakemake'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]", out
