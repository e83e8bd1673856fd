"""springflow benchmarks: measured side by side in one run, written with the machine.

    python benchmarks/bench.py            # full (about 5 minutes on 2 cores)
    python benchmarks/bench.py --quick    # small sizes only

Writes benchmarks/results.json and benchmarks/RESULTS.md. Compare ratios measured in one
run: the machines are shared and noisy.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from springflow.dynamics import build_ensemble  # noqa: E402
from springflow.io import write_json  # noqa: E402
from springflow.mesh import regular  # noqa: E402
from springflow.relax import minimize  # noqa: E402
from springflow.simulate import run_nve  # noqa: E402


def machine() -> dict:
    cpu = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "platform": platform.platform(), "date": time.strftime("%Y-%m-%d %H:%M:%S")}


def uniform_ensemble(m, replicas: int, first_replica: int = 0):
    """``replicas`` copies of network ``m`` disturbed uniformly at Gamma = 0.1 (seed 1)."""
    return build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.1}, replicas,
                          1, first_replica=first_replica)


def numpy_verlet(x, v, bonds, dt, steps):
    """Independent vectorized velocity-Verlet for unit masses and k0 = l0 = 1 springs."""
    x, v = x.copy(), v.copy()
    i, j = bonds[:, 0], bonds[:, 1]
    n = len(x)

    def force(x):
        d = x[j] - x[i]
        ln = np.sqrt(np.einsum("ij,ij->i", d, d))
        f = ((ln - 1.0) / ln)[:, None] * d
        out = np.empty_like(x)
        for k in range(3):
            out[:, k] = np.bincount(i, f[:, k], n) - np.bincount(j, f[:, k], n)
        return out, 0.5 * np.sum((ln - 1.0) ** 2)

    f, _ = force(x)
    t0 = time.perf_counter()
    for _ in range(steps):
        v += 0.5 * dt * f
        x += dt * v
        f, pe = force(x)
        v += 0.5 * dt * f
    wall = time.perf_counter() - t0
    return 0.5 * np.sum(v * v) + pe, wall


def throughput_steps(V: int) -> int:
    """Steps of a throughput run: about 2e7 atom-steps (a loop of ~0.5 s), 1000 at least."""
    return int(min(200_000, max(1000, 2e7 // V)))


def bench_throughput(sizes, steps, work, repeats):
    """(a) LAMMPS against numpy: energies after ``steps`` steps, and throughput.

    The agreement run has ``steps`` steps (both integrators); the LAMMPS throughput is the
    median over ``repeats`` runs of :func:`throughput_steps` steps each, so that the loop
    is long against start-up and timer noise.
    """
    rows = []
    for p in sizes:
        m = regular(p, 0)
        ens = uniform_ensemble(m, 1)
        res = run_nve(ens, dt=0.01, steps=steps, workdir=work / f"tp{p}", progress_every=steps)
        e_lmp = float(res.etotal[-1])
        e_np, wall_np = numpy_verlet(ens.positions, ens.velocities, ens.bonds, 0.01, steps)
        n = throughput_steps(m.V)
        rates = []
        for k in range(repeats):
            r = run_nve(ens, dt=0.01, steps=n, workdir=work / f"tp{p}_{k}", progress_every=n)
            rates.append(m.V * n / r.loop_seconds)
        lammps_rate, numpy_rate = float(np.median(rates)), m.V * steps / wall_np
        rows.append({"V": m.V, "steps": steps, "throughput_steps": n, "repeats": repeats,
                     "lammps_atom_steps_per_s": lammps_rate,
                     "lammps_min": float(min(rates)), "lammps_max": float(max(rates)),
                     "numpy_atom_steps_per_s": numpy_rate,
                     "ratio_lammps_over_numpy": lammps_rate / numpy_rate,
                     "energy_lammps": e_lmp, "energy_numpy": e_np,
                     "energy_rel_difference": abs(e_lmp - e_np) / abs(e_np),
                     "agree_12_digits": abs(e_lmp - e_np) / abs(e_np) < 1e-12})
        print(rows[-1], flush=True)
    return rows


def openmm_run(x, v, bonds, dt, steps, integrator="velocity-verlet"):
    """The same network in OpenMM (CPU platform, one thread, HarmonicBondForce k = 1,
    r0 = 1, unit masses, no other force): (energy after ``steps``, loop wall seconds).

    ``velocity-verlet``: a CustomIntegrator doing exactly LAMMPS's kick-drift-kick, so the
    energies are comparable step for step. ``leapfrog``: OpenMM's VerletIntegrator, whose
    velocities live at half steps (its kinetic energy, and so its total energy, is then
    not the velocity-Verlet one; only its speed is compared).
    """
    import openmm as mm

    system = mm.System()
    for _ in range(len(x)):
        system.addParticle(1.0)
    hb = mm.HarmonicBondForce()
    for i, j in bonds:
        hb.addBond(int(i), int(j), 1.0, 1.0)
    system.addForce(hb)
    if integrator == "velocity-verlet":
        integ = mm.CustomIntegrator(dt)
        integ.addUpdateContextState()
        integ.addComputePerDof("v", "v+0.5*dt*f/m")
        integ.addComputePerDof("x", "x+dt*v")
        integ.addComputePerDof("v", "v+0.5*dt*f/m")
    else:
        integ = mm.VerletIntegrator(dt)
    platform = mm.Platform.getPlatformByName("CPU")
    ctx = mm.Context(system, integ, platform, {"Threads": "1"})
    ctx.setPositions(x)
    ctx.setVelocities(v)
    integ.step(1)  # set up the kernels outside the timing
    ctx.setPositions(x)
    ctx.setVelocities(v)
    t0 = time.perf_counter()
    integ.step(steps)
    wall = time.perf_counter() - t0
    st = ctx.getState(getEnergy=True)
    e = st.getKineticEnergy()._value + st.getPotentialEnergy()._value
    return float(e), wall


def bench_openmm(sizes, steps, work, repeats):
    """(g) A peer engine: OpenMM beside LAMMPS and numpy on the same networks, starts and
    dt, energies after the same ``steps``, and throughput (median of ``repeats``)."""
    try:
        import openmm  # noqa: F401
    except ImportError:
        print("OpenMM not installed (python -m pip install -e '.[bench]'): skipped")
        return []
    rows = []
    for p in sizes:
        m = regular(p, 0)
        ens = uniform_ensemble(m, 1)
        x, v, b = ens.positions, ens.velocities, ens.bonds
        res = run_nve(ens, dt=0.01, steps=steps, workdir=work / f"om{p}", progress_every=steps)
        e_lmp = float(res.etotal[-1])
        e_np, _ = numpy_verlet(x, v, b, 0.01, steps)
        e_vv, _ = openmm_run(x, v, b, 0.01, steps)
        n = throughput_steps(m.V)
        n_omm = max(200, int(2e5 // m.V))  # OpenMM is far slower here: a shorter loop
        rates = {"lammps": [], "openmm_vv": [], "openmm_leapfrog": []}
        for k in range(repeats):
            r = run_nve(ens, dt=0.01, steps=n, workdir=work / f"om{p}_{k}", progress_every=n)
            rates["lammps"].append(m.V * n / r.loop_seconds)
            rates["openmm_vv"].append(m.V * n_omm / openmm_run(x, v, b, 0.01, n_omm)[1])
            rates["openmm_leapfrog"].append(m.V * n_omm / openmm_run(x, v, b, 0.01, n_omm,
                                                                     "leapfrog")[1])
        med = {k: float(np.median(r)) for k, r in rates.items()}
        rows.append({"V": m.V, "steps": steps, "throughput_steps": n,
                     "openmm_throughput_steps": n_omm, "repeats": repeats,
                     "lammps_atom_steps_per_s": med["lammps"],
                     "openmm_vv_atom_steps_per_s": med["openmm_vv"],
                     "openmm_leapfrog_atom_steps_per_s": med["openmm_leapfrog"],
                     "openmm_vv_over_lammps": med["openmm_vv"] / med["lammps"],
                     "energy_lammps": e_lmp, "energy_numpy": e_np, "energy_openmm_vv": e_vv,
                     "openmm_vs_lammps_rel_difference": abs(e_vv - e_lmp) / abs(e_lmp),
                     "openmm_vs_numpy_rel_difference": abs(e_vv - e_np) / abs(e_np)})
        print(rows[-1], flush=True)
    return rows


def bench_ensemble(Rs, steps, work, repeats):
    """(b) R replicas in one run against one long single-replica run of R x steps steps
    (the same atom-steps and the same rows of output) and against R separate runs.

    Cost per atom-step is LAMMPS loop time over atom-steps, median over ``repeats`` pairs
    run back to back; the overhead is the median of the pairs' ratios. Wall times include
    start-up, as a workflow job sees it.
    """
    m = regular(7, 0)
    rows = []
    obs = {"energies": 10}
    for R in Rs:
        ens, one = uniform_ensemble(m, R), uniform_ensemble(m, 1)
        atom_steps = R * m.V * steps
        ens_ns, long_ns, ens_wall = [], [], []
        for k in range(repeats):
            t0 = time.perf_counter()
            r = run_nve(ens, dt=0.01, steps=steps, workdir=work / f"ens{R}_{k}", observables=obs)
            ens_wall.append(time.perf_counter() - t0)
            ens_ns.append(1e9 * r.loop_seconds / atom_steps)
            r = run_nve(one, dt=0.01, steps=R * steps, workdir=work / f"long{R}_{k}",
                        observables=obs)
            long_ns.append(1e9 * r.loop_seconds / atom_steps)
        t0 = time.perf_counter()
        loops = 0.0
        for k in range(R):
            single = uniform_ensemble(m, 1, first_replica=k)
            r = run_nve(single, dt=0.01, steps=steps, workdir=work / f"sep{R}_{k}",
                        observables=obs)
            loops += r.loop_seconds
        wall_sep = time.perf_counter() - t0
        e_ns, l_ns = float(np.median(ens_ns)), float(np.median(long_ns))
        # each pair ran back to back, so its ratio sees the same load of the machine
        pair = [float(a / b - 1.0) for a, b in zip(ens_ns, long_ns, strict=True)]
        rows.append({"R": R, "V": m.V, "steps": steps, "repeats": repeats,
                     "ensemble_ns_per_atom_step": e_ns,
                     "long_single_ns_per_atom_step": l_ns,
                     "overhead_over_long_single": float(np.median(pair)),
                     "overhead_min": min(pair), "overhead_max": max(pair),
                     "overhead_per_pair": pair,
                     "separate_ns_per_atom_step": 1e9 * loops / atom_steps,
                     "ensemble_wall_s": float(np.median(ens_wall)),
                     "separate_wall_s": wall_sep,
                     "wall_speedup": wall_sep / float(np.median(ens_wall))})
        print(rows[-1], flush=True)
    return rows


def bench_ranks(sizes, work):
    """(c) 1 against 2 MPI ranks, :func:`throughput_steps` steps each."""
    rows = []
    for p in sizes:
        m = regular(p, 0)
        ens = uniform_ensemble(m, 1)
        steps = throughput_steps(m.V)
        out = {"V": m.V, "steps": steps}
        for n in (1, 2):
            r = run_nve(ens, dt=0.01, steps=steps, workdir=work / f"np{n}_{p}", nprocs=n,
                        progress_every=1000)
            out[f"loop_s_np{n}"] = r.loop_seconds
            out[f"energy_np{n}"] = float(r.etotal[1])  # after 1000 steps
        out["speedup"] = out["loop_s_np1"] / out["loop_s_np2"]
        # after 1000 steps: later, round-off separates the two trajectories (chaos)
        out["energy_rel_difference"] = abs(out["energy_np1"] - out["energy_np2"]) / abs(
            out["energy_np1"])
        rows.append(out)
        print(out, flush=True)
    return rows


def bench_observables(work, repeats):
    """What the observables cost: the (7,0) ensemble of 4 replicas with each observable of
    the workflow's scenes (cadences in steps as the default config renders them), median
    atom-steps/s over ``repeats`` interleaved rounds."""
    m = regular(7, 0)
    ens = uniform_ensemble(m, 4)
    steps = 10000
    cases = {"none": {}, "energies every 5": {"energies": 5},
             "energies every 10": {"energies": 10}, "rg every 50": {"rg": 50},
             "velocities every 100": {"velocities": 100}}
    rates = {k: [] for k in cases}
    for k in range(repeats):
        for c, (name, obs) in enumerate(cases.items()):
            r = run_nve(ens, dt=0.01, steps=steps, workdir=work / f"obs{k}_{c}",
                        observables=obs)
            rates[name].append(len(ens.positions) * steps / r.loop_seconds)
    base = float(np.median(rates["none"]))
    rows = [{"observables": name, "V": m.V, "replicas": 4, "steps": steps, "repeats": repeats,
             "atom_steps_per_s": float(np.median(v)),
             "relative_to_none": float(np.median(v)) / base} for name, v in rates.items()]
    for r in rows:
        print(r, flush=True)
    return rows


def bench_two_at_once(work, repeats):
    """One bare (7,0) run alone against two started together (as ``--cores 2`` runs two
    jobs): atom-steps/s of each, median over ``repeats`` rounds."""
    from concurrent.futures import ThreadPoolExecutor

    m = regular(7, 0)
    ens = uniform_ensemble(m, 1)
    steps = throughput_steps(m.V)

    def one(tag):
        r = run_nve(ens, dt=0.01, steps=steps, workdir=work / tag, progress_every=steps)
        return m.V * steps / r.loop_seconds

    alone, paired = [], []
    for k in range(repeats):
        alone.append(one(f"alone{k}"))
        with ThreadPoolExecutor(2) as pool:
            paired += list(pool.map(one, (f"pair{k}a", f"pair{k}b")))
    row = {"V": m.V, "steps": steps, "repeats": repeats,
           "alone_atom_steps_per_s": float(np.median(alone)),
           "two_at_once_atom_steps_per_s": float(np.median(paired)),
           "two_at_once_min": float(min(paired)), "two_at_once_max": float(max(paired)),
           "ratio": float(np.median(paired) / np.median(alone))}
    print(row, flush=True)
    return [row]


def bench_minimizers(work, maxiter):
    m = regular(7, 0)
    rows = []
    for style in ("sd", "cg", "fire"):
        for dl_c in (1e-5, 1e-7, 1e-10):
            t0 = time.perf_counter()
            r = minimize(m.positions, m.bonds, dl_c=dl_c, style=style, maxiter=maxiter,
                         workdir=work / f"min_{style}_{dl_c:g}")
            rows.append({"minimizer": style, "dl_c": dl_c, "reached": r.max_dl < dl_c,
                         "max_dl": r.max_dl, "iterations": r.iterations,
                         "wall_s": time.perf_counter() - t0})
            print(rows[-1], flush=True)
    return rows


KEEP_MARKER = "<!-- below: measured separately, kept when bench.py rewrites this file -->"


def markdown(res: dict) -> str:
    m = res["machine"]
    out = ["# springflow benchmarks", "",
           f"Machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}, {m['platform']}; "
           f"run {m['date']}. Command: `python benchmarks/bench.py`.", ""]

    def table(rows, cols):
        lines = ["| " + " | ".join(cols) + " |", "|" + " --- |" * len(cols)]
        for r in rows:
            cells = []
            for c in cols:
                v = r.get(c)
                cells.append(f"{v:.3g}" if isinstance(v, float) else str(v))
            lines.append("| " + " | ".join(cells) + " |")
        return lines

    out += ["## a. NVE throughput: LAMMPS (as the workflow renders it) against numpy", "",
            "Energies compared after `steps`; LAMMPS throughput: median (min, max) over "
            "`repeats` runs of `throughput_steps` steps; numpy timed on the `steps` run.", ""]
    out += table(res["throughput"], ["V", "steps", "throughput_steps", "repeats",
                                      "lammps_atom_steps_per_s", "lammps_min", "lammps_max",
                                      "numpy_atom_steps_per_s", "ratio_lammps_over_numpy",
                                      "energy_rel_difference", "agree_12_digits"])
    out += ["", "## b. Ensemble of R replicas in one run against one long single-replica run "
            "(R x steps steps) and R separate runs", "",
            "Loop cost per atom-step, median over `repeats` pairs run back to back; overhead: "
            "median (min, max) of the pairs' ratios; wall times include LAMMPS start-up.", ""]
    out += table(res["ensemble"], ["R", "V", "steps", "repeats", "ensemble_ns_per_atom_step",
                                    "long_single_ns_per_atom_step",
                                    "overhead_over_long_single", "overhead_min",
                                    "overhead_max", "separate_ns_per_atom_step",
                                    "ensemble_wall_s", "separate_wall_s", "wall_speedup"])
    out += ["", "## c. 1 against 2 MPI ranks", ""]
    out += table(res["ranks"], ["V", "steps", "loop_s_np1", "loop_s_np2", "speedup",
                                 "energy_rel_difference"])
    out += ["", "## a2. What the observables cost (ensemble of 4 (7,0) replicas)", ""]
    out += table(res["observables"], ["observables", "V", "replicas", "steps", "repeats",
                                       "atom_steps_per_s", "relative_to_none"])
    out += ["", "## a3. One run alone against two at once (the 2 cores of `--cores 2`)", ""]
    out += table(res["two_at_once"], ["V", "steps", "repeats", "alone_atom_steps_per_s",
                                       "two_at_once_atom_steps_per_s", "two_at_once_min",
                                       "two_at_once_max", "ratio"])
    if res.get("openmm"):
        out += ["", "## g. A peer engine: OpenMM (CPU, 1 thread) beside LAMMPS and numpy", "",
                "Same networks, starts and dt = 0.01; energies after `steps` (OpenMM with a "
                "velocity-Verlet CustomIntegrator, step for step LAMMPS's scheme); throughput "
                "median over `repeats` runs (LAMMPS `throughput_steps`, OpenMM "
                "`openmm_throughput_steps` steps), also for OpenMM's leap-frog "
                "VerletIntegrator.", ""]
        out += table(res["openmm"], ["V", "steps", "repeats", "openmm_throughput_steps",
                                      "lammps_atom_steps_per_s",
                                      "openmm_vv_atom_steps_per_s",
                                      "openmm_leapfrog_atom_steps_per_s",
                                      "openmm_vv_over_lammps",
                                      "openmm_vs_lammps_rel_difference",
                                      "openmm_vs_numpy_rel_difference"])
    out += ["", "## d. Minimizers on (7,0)", ""]
    out += table(res["minimizers"], ["minimizer", "dl_c", "reached", "max_dl", "iterations",
                                      "wall_s"])
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "benchmarks"))
    ap.add_argument("--only", default="", help="comma-separated sections to rerun (the "
                    "others are kept from results.json), e.g. openmm")
    a = ap.parse_args()
    sections = {
        "throughput": lambda w: bench_throughput(sizes, 1000, w, 1 if a.quick else 5),
        "ensemble": lambda w: bench_ensemble([1, 4] if a.quick else [1, 4, 16, 64],
                                             1000 if a.quick else 5000, w,
                                             1 if a.quick else 5),
        "observables": lambda w: bench_observables(w, 1 if a.quick else 3),
        "two_at_once": lambda w: bench_two_at_once(w, 1 if a.quick else 3),
        "ranks": lambda w: bench_ranks([10] if a.quick else [10, 32, 100], w),
        "minimizers": lambda w: bench_minimizers(w, 20000 if a.quick else 300000),
        "openmm": lambda w: bench_openmm([1, 7] if a.quick else [1, 2, 7, 10, 32], 1000,
                                         w, 1 if a.quick else 3),
    }
    sizes = [1, 2, 7, 10] if a.quick else [1, 2, 7, 10, 32, 100]
    only = a.only.split(",") if a.only else list(sections)
    unknown = set(only) - set(sections)
    if unknown:
        ap.error(f"--only: unknown sections {sorted(unknown)}; known: {sorted(sections)}")
    previous = Path(a.out) / "results.json"
    res = json.loads(previous.read_text()) if a.only and previous.is_file() else {}
    with tempfile.TemporaryDirectory(prefix="springflow-bench-") as tmp:
        work = Path(tmp)
        res.update({"machine": machine(),
                    "lammps_version": subprocess.run(
                        [sys.executable, "-c", "import lammps; print(lammps.__version__)"],
                        capture_output=True, text=True).stdout.strip()})
        for name in only:
            res[name] = sections[name](work)
            res.setdefault("sections_run", {})[name] = machine()["date"]
    out = Path(a.out)
    write_json(out / "results.json", res)
    results_md = out / "RESULTS.md"
    kept = ""  # the workflow measurement (e) and the targets are measured separately
    if results_md.is_file() and KEEP_MARKER in results_md.read_text():
        kept = results_md.read_text().split(KEEP_MARKER, 1)[1]
    results_md.write_text(markdown(res) + ("\n" + KEEP_MARKER + kept if kept else ""))
    print(markdown(res))


if __name__ == "__main__":
    main()
