"""Predicted LAMMPS cost of a configuration's dynamics from its atom-steps.

    python benchmarks/predict_cost.py config.paper.yaml [atom_steps_per_second]
        [--calibrate=RESULTS | --workflow=RUN] [--collapse=CRUMPLING_JSON] [--json=PATH]
        [--overlay=FILE ...]

The config is the given file merged onto the ``config.yaml`` of its folder, as ``snakemake
--directory FOLDER --configfile FILE`` merges it (:func:`springflow.config.merged_config`:
``config.paper.yaml`` onto the repository's ``config.yaml``, ``.test/config.yaml`` alone);
``config.yaml`` alone prices the default run. Each file is read as the workflow reads it
(a repeated key is refused). ``--calibrate=RESULTS`` also prices the relaxations from the
``minimize`` benchmarks of an earlier run's results/ (a network measured there costs what it
cost; others, the median per-particle cost of their kind and multi-start regime).
``--workflow=RUN`` prices the whole workflow (:func:`predict_workflow`) from a finished run
in the directory RUN (its results/, Snakemake log and ``time.txt``), which also serves as
the calibration. Halting and retiring crumpling jobs are priced at their expected length
from collapse times (:func:`collapse_sources`): the calibration run's crumpling.json where it
knows the case, else the fixed 60-replica record
``benchmarks/data/fixed60-crumpling-collapse.json.gz`` (every network and Gamma of the
paper's crumpling scenes); ``--collapse=CRUMPLING_JSON`` takes them from that file alone.
The first lines say which source priced how many jobs, and which none could price (those
run their whole window in the prediction).
``--json=PATH`` writes the prediction (seconds on 2 cores,
``total_seconds_2cores``: the whole workflow with ``--workflow``) for
:mod:`springflow.reference`'s provenance.

Counts every NVE job's atom-steps (particles x replicas x steps, a halting job's at its
expected length) and divides by the rate measured by
benchmarks/bench.py (default: the V = 1002 LAMMPS throughput in benchmarks/results.json).
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))  # workflow_share

from collapse_data import FIXED60, load_collapse  # noqa: E402

from springflow import networks  # noqa: E402
from springflow.cli import UserError, tool  # noqa: E402
from springflow.config import merged_config  # noqa: E402
from springflow.defaults import DEFAULTS  # noqa: E402
from springflow.scenes import scene_cases  # noqa: E402


def atom_steps(cfg: dict, sources: list[tuple[str, list[dict]]] | None = None) -> list[dict]:
    """Every NVE job's atom-steps (particles x replicas x steps). ``sources`` price a job
    that halts (``halt_below``, :func:`expected_halt_fraction`) or runs the sequential design
    (:func:`expected_sequential_fraction`) at its expected length: ``(label, collapse rows)``
    pairs (:func:`collapse_sources`) tried in order, the first that knows the case pricing
    it. A case no source knows, or any job without ``sources``, is priced in full. Each row
    names its source (``priced_from``: a label, or None for in full)."""
    sources = sources or []
    rows = []
    for name, sc in (cfg.get("scenes") or {}).items():
        dt = sc.get("dt", 0.01)
        steps = int(round(sc["duration"] / dt))
        for net in sc["networks"]:
            spec = networks.resolve(net, cfg)
            V = networks.size(spec)
            for case, dist in scene_cases(sc).items():
                halting = bool("gamma" in dist and (sc.get("sequential")
                                                    or sc.get("halt_below")))
                frac, src = (_price_case(sources, sc, net, networks.family(spec),
                                         dist["gamma"]) if halting else (None, None))
                rows.append({"scene": name, "network": net, "case": case,
                             "atom_steps": V * sc["replicas"] * steps * (
                                 1.0 if frac is None else frac),
                             "upper_bound_atom_steps": V * sc["replicas"] * steps,
                             "fraction": 1.0 if frac is None else frac, "priced_from": src,
                             "halting": halting})
    return rows


def _price_case(sources, sc: dict, net: str, family: str,
                gamma: float) -> tuple[float | None, str | None]:
    """(fraction, label) from the first source that knows this case, else (None, None)."""
    for label, col in sources:
        frac = _case_fraction(col, sc, net, family, gamma)
        if frac is not None:
            return frac, label
    return None, None


def _case_fraction(collapse: list[dict], sc: dict, net: str, family: str,
                   gamma: float) -> float | None:
    """The expected fraction of one halting or sequential case, None where ``collapse``
    knows nothing of it."""
    retire = float(sc.get("retire_every", DEFAULTS["scene"]["retire_every"]))
    if sc.get("sequential"):
        return expected_sequential_fraction(collapse, net, family, gamma, sc, retire)
    return expected_halt_fraction(collapse, family, gamma, sc["replicas"], sc["duration"],
                                  f"{sc['halt_below']:g}", retire)


def expected_halt_fraction(collapse: list[dict], family: str, gamma: float, replicas: int,
                           window: float, threshold: str,
                           retire_every: float = 0.0) -> float | None:
    """Expected fraction of its window's atom-steps a halting crumpling job runs.

    With retirement (``retire_every`` > 0, lammps_inputs/in.retire) each replica runs until
    the first check after its own crossing, E[min(tau_i + retire_every / 2, window)] /
    window. Without, the job stops when the last of its ``replicas`` crosses the halt
    threshold, E[min(max_i tau_i, window)] / window,
    with tau_i drawn from the calibration run's collapse times of the same family at the
    nearest Gamma at or below ``gamma`` (pooled over its networks; slower, so conservative),
    replicas censored there counted as never crossing. None where nothing is known."""
    import numpy as np

    rows = [c for c in collapse if c["family"] == family and c["gamma"] <= gamma + 1e-12]
    if not rows:
        return None
    # the halt threshold's reading, else the deepest measured (crossed a bit earlier)
    t, ok = _times_at_top(rows, lambda by: by.get(threshold) or by[min(
        (k for k in by if k[0].isdigit()), key=float)])
    if retire_every > 0:
        return float((np.minimum(t[ok] + retire_every / 2, window).sum()
                      + window * (~ok).sum()) / (len(t) * window))
    grid = np.linspace(0.0, window, 2001)
    cdf = (t[ok][None, :] <= grid[:, None]).sum(axis=1) / len(t)  # censored: never
    survive = 1.0 - cdf ** replicas  # P(the last replica has not crossed by t)
    return float(np.trapezoid(survive, grid) / window)


def _times_at_top(rows: list[dict], reading):
    """(times, collapsed) of the collapse rows at the largest Gamma among ``rows``, pooled,
    from the reading ``reading(tau_c_by_reading)`` picks."""
    import numpy as np

    g = max(c["gamma"] for c in rows)
    rds = [reading(c["tau_c_by_reading"]) for c in rows if abs(c["gamma"] - g) < 1e-12]
    return (np.array([t for rd in rds for t in rd["times"]], float),
            np.array([not x for rd in rds for x in rd["censored"]], bool))


def expected_sequential_fraction(collapse: list[dict], name: str, family: str, gamma: float,
                                 scene: dict, retire_every: float) -> float | None:
    """Expected fraction of its fixed design's atom-steps a sequential crumpling job runs
    (:mod:`springflow.analysis.sequential`): the calibration's collapse times of this
    network at this Gamma when it has them (a sequential case runs the fixed design's first
    replicas, so this is its exact replay), else of its family at the nearest Gamma at or
    below, pooled; each replica run to min(tau + retire_every / 2, window). None where
    nothing is known (no rows, or fewer replicas than the design's ``replicas``: a
    sequential run's decided cases stop short of them)."""
    import numpy as np

    from springflow.analysis.crumpling import deepest_reading
    from springflow.analysis.sequential import replicas_needed

    same = [c for c in collapse if c["name"] == name and abs(c["gamma"] - gamma) < 1e-12]
    rows = same or [c for c in collapse if c["family"] == family
                    and c["gamma"] <= gamma + 1e-12]
    if not rows:
        return None
    t, ok = _times_at_top(rows, lambda by: by[deepest_reading(by)])
    R, window = int(scene["replicas"]), float(scene["duration"])
    if len(t) < R:
        return None
    t, ok = t[:R], ok[:R]
    ok &= t <= window  # censored at this scene's window
    n, _ = replicas_needed(t, ok, R, int(scene["sequential"]["batch"]),
                           float(scene["sequential"]["precision"]))
    run = np.where(ok[:n], np.minimum(t[:n] + retire_every / 2, window), window)
    return float(run.sum() / (R * window))


def nve_fixed_cost(results: Path) -> tuple[float, int]:
    """(mean seconds outside the integration loop per NVE job, jobs measured) of an earlier
    run: each job's ``benchmark:`` wall time minus the 'Loop time' of its LAMMPS log
    (``benchmarks/nve_fixed_cost.py`` reads them)."""
    from nve_fixed_cost import jobs  # benchmarks/

    extra = [j["wall"] - j["loops"] for j in jobs(results)]
    return (sum(extra) / len(extra) if extra else 0.0), len(extra)


def relaxation_networks(cfg: dict) -> list[str]:
    """Canonical names of every network the config relaxes (scenes, products, study)."""
    from springflow.products.stress_free_study import study_networks

    names = [n for sc in (cfg.get("scenes") or {}).values() for n in sc["networks"]]
    names += (cfg.get("shapes") or {}).get("networks", [])
    names += (cfg.get("work_precision") or {}).get("networks", [])
    return list(dict.fromkeys(networks.canonical_list(names, cfg) + study_networks(cfg)))


def calibration(results: Path) -> dict[str, float]:
    """{network: wall seconds} of the minimize jobs of an earlier run (Snakemake's
    ``benchmark:`` files under results/benchmarks/minimize/)."""
    out = {}
    for f in sorted((results / "benchmarks" / "minimize").glob("*.tsv")):
        rows = f.read_text().splitlines()
        if len(rows) >= 2:
            out[f.stem] = float(rows[-1].split("\t")[0])
    return out


def calibration_stops(results: Path) -> dict[str, bool]:
    """{network: whether its relaxation ran with the force-free stop} of an earlier run,
    from each relaxed network's record (its ``strategy``)."""
    out = {}
    for f in sorted((results / "relaxed").glob("*/relax.json")):
        strategy = json.loads(f.read_text()).get("strategy") or {}
        out[f.parent.name] = strategy.get("force_free_below") is not None
    return out


def predict_relaxations(cfg: dict, measured: dict[str, float],
                        stops: dict[str, bool] | None = None) -> tuple[float, list[str]]:
    """Predicted wall seconds of the config's relaxations: a network measured before costs
    what it cost; another costs what the measured networks of its family and multi-start
    regime cost per particle (median), times its V. Given ``stops`` (the calibration's
    :func:`calibration_stops`), the regime also says whether the force-free stop applies
    (:func:`springflow.defaults.relaxation_for`), and a network measured under the other
    setting counts as not measured. Returns (seconds, networks guessed)."""
    import numpy as np

    from springflow.defaults import relaxation_for, section

    relaxation = section("relaxation", cfg)
    cap = relaxation.get("multistart_max_V")

    def regime(name):
        spec = networks.resolve(name, cfg)
        V = networks.size(spec)
        multi = networks.family(spec) == "amorphous" and (cap is None or V <= cap)
        stop = None if stops is None else \
            "force_free_below" in relaxation_for(relaxation, spec["kind"], V)
        return (networks.family(spec), multi, stop), V

    per_V = {}
    for name, wall in measured.items():
        try:
            (fam, multi, _), V = regime(name)
        except Exception:  # noqa: BLE001 - a stale name of another config
            continue
        key = (fam, multi, None if stops is None else stops.get(name, False))
        per_V.setdefault(key, []).append(wall / V)
    total, guessed = 0.0, []
    for name in relaxation_networks(cfg):
        key, V = regime(name)
        if name in measured and (stops is None or stops.get(name, False) == key[2]):
            total += measured[name]
            continue
        rates = per_V.get(key) or [w for k, ws in per_V.items() if k[:2] == key[:2]
                                   for w in ws] or [w for ws in per_V.values() for w in ws]
        total += float(np.median(rates)) * V
        guessed.append(name)
    return total, guessed


NVE_LOG = re.compile(r"^Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with "
                     r"(\d+) atoms", re.M)


def nve_jobs_measured(results: Path) -> list[dict]:
    """Every NVE job of an earlier run: atoms, steps run, LAMMPS loop seconds (per core) and
    the ``benchmark:`` wall seconds of the job (results/benchmarks/nve/)."""
    out = []
    for tsv in sorted((results / "benchmarks" / "nve").glob("*/*/*.tsv")):
        scene, net, case = tsv.parent.parent.name, tsv.parent.name, tsv.stem
        rows = tsv.read_text().splitlines()
        runs = [m for lg in (results / scene / net / case / "lammps").glob("*.log")
                for m in NVE_LOG.finditer(lg.read_text(errors="replace"))]
        if len(rows) < 2 or not runs:
            continue
        out.append({"scene": scene, "atoms": int(runs[0].group(4)),
                    "atom_steps": sum(int(m.group(3)) * int(m.group(4)) for m in runs),
                    "loop": sum(float(m.group(1)) * int(m.group(2)) for m in runs),
                    "wall": float(rows[-1].split("\t")[0])})
    return out


def replica_cases(cfg: dict, scenes: list[str]) -> float:
    """Sum over the given scenes of cases x replicas x networks: the data a product reads."""
    total = 0.0
    for name in scenes:
        sc = (cfg.get("scenes") or {}).get(name)
        if sc:
            total += len(scene_cases(sc)) * sc["replicas"] * len(sc["networks"])
    return total


def product_scenes(cfg: dict, rule: str) -> list[str]:
    """The scenes a product rule reads: its config section's ``*scene`` / ``*scenes`` keys
    (and the crumpling dt check's scene)."""
    sec = cfg.get(rule) or {}
    out = []
    for key, v in sec.items():
        if key.endswith("scene") and isinstance(v, str):
            out.append(v)
        elif key.endswith("scenes") and isinstance(v, list):
            out += v
        elif isinstance(v, dict) and isinstance(v.get("scene"), str):
            out.append(v["scene"])
    return list(dict.fromkeys(out))


def predict_workflow(cfg: dict, cal_cfg: dict, run_dir: Path,
                     collapse: list[dict] | None, loop_rate: float | None = None) -> dict:
    """Wall seconds of the whole workflow of ``cfg`` on the machine of an earlier, finished
    run of ``cal_cfg`` in ``run_dir`` (its results/, Snakemake log and, if present,
    ``time.txt`` of ``/usr/bin/time -v``), every stage priced from what that run measured:

    - NVE jobs: atom-steps (halting and retirement priced) at the run's own loop rate
      (atom-steps per loop-second of its NVE jobs, which ran as the workflow runs them: two
      at once, with observables) or ``loop_rate`` where given, plus a cost outside the
      loop linear in the job's atoms (least squares over the run's NVE jobs: start-up, data
      file, outputs);
    - relaxations: :func:`predict_relaxations`; stress-free methods: their CPU budget times
      the run's measured wall over budget;
    - builds, modes, numerics: the run's mean job wall times the config's job count (scaled
      by networks); products: the run's wall scaled by the replica-cases they read;
    - wall: the summed job wall over the run's concurrency (summed job wall / wall), which
      carries the scheduler and the two cores' sharing.
    """
    from workflow_share import cpu_seconds, rule_wall

    results = run_dir / "results"
    logs = sorted((run_dir / ".snakemake" / "log").glob("*.snakemake.log"))
    if not logs:
        raise SystemExit(f"--workflow={run_dir}: no Snakemake log under .snakemake/log")
    # the run itself: the log with the most finished jobs (not a later partial rerun)
    log = max(logs, key=lambda f: sum(n for n, _ in rule_wall(f).values()))
    walls = rule_wall(log)
    jobs = nve_jobs_measured(results)
    rate = loop_rate or sum(j["atom_steps"] for j in jobs) / sum(j["loop"] for j in jobs)
    nve, (a, b) = _nve_seconds(cfg, collapse, jobs, rate)
    stages = {"nve": nve}
    relax, _ = predict_relaxations(cfg, calibration(results), calibration_stops(results))
    stages["minimize"] = relax
    stages["stress_free_method"] = _stress_free_seconds(cfg, cal_cfg, walls)
    stages.update(_other_stages(cfg, cal_cfg, walls, log, set(stages)))
    time_file = run_dir / "time.txt"
    # the run's summed job wall, from the same sources as the stages (benchmark files where
    # the rule has them: finer than the log's 1 s stamps)
    cal_stage = {r: w for r, (_, w) in walls.items()}
    cal_stage["nve"] = sum(j["wall"] for j in jobs)
    cal_stage["minimize"] = sum(calibration(results).values())
    cal_sum = sum(cal_stage.values())
    if time_file.is_file():
        _, cal_wall = cpu_seconds(time_file)
    else:  # the log's first and last time stamps
        cal_wall = _log_span(log)
    concurrency = cal_sum / cal_wall
    total = sum(stages.values())
    return {"workflow_calibration": str(run_dir), "workflow_rate_atom_steps_per_s": rate,
            "nve_fixed_seconds": {"intercept": float(a), "per_atom": float(b),
                                  "jobs_fitted": len(jobs)},
            "stage_job_seconds": {k: float(v) for k, v in stages.items()},
            "calibration_job_seconds": cal_sum, "calibration_wall_seconds": cal_wall,
            "concurrency": concurrency, "job_seconds": total,
            "wall_seconds": total / concurrency}


def _nve_seconds(cfg: dict, collapse, jobs: list[dict], rate: float):
    """Job seconds of ``cfg``'s NVE jobs: their atom-steps at ``rate`` plus a cost outside
    the loop linear in a job's atoms, fitted to the calibration's ``jobs`` (least squares);
    returns the seconds and the fit's (intercept s, s per atom)."""
    import numpy as np

    A = np.array([[1.0, j["atoms"]] for j in jobs])
    out_loop = np.array([j["wall"] - j["loop"] for j in jobs])
    (a, b), *_ = np.linalg.lstsq(A, out_loop, rcond=None)
    rows = atom_steps(cfg, collapse)
    atoms_of = {}
    for name, sc in (cfg.get("scenes") or {}).items():
        for net in sc["networks"]:
            atoms_of[(name, net)] = networks.size(networks.resolve(net, cfg)) * sc["replicas"]
    nve = sum(r["atom_steps"] for r in rows) / rate
    nve_fixed = sum(max(a + b * atoms_of[(r["scene"], r["network"])], 0.0) for r in rows)
    return nve + nve_fixed, (a, b)


def _stress_free_seconds(cfg: dict, cal_cfg: dict, walls: dict) -> float:
    """The stress-free methods' job seconds: their CPU budget times the calibration's
    measured wall per budget second."""
    st, cst = cfg.get("stress_free_study") or {}, cal_cfg.get("stress_free_study") or {}
    n_m = len(st.get("methods") or {}) * len(st.get("method_sizes") or [])
    n_cm = len(cst.get("methods") or {}) * len(cst.get("method_sizes") or [])
    per_budget = 1.0
    if "stress_free_method" in walls and n_cm:
        per_budget = walls["stress_free_method"][1] / (n_cm * float(cst.get("cpu_budget_s",
                                                                            60.0)))
    return n_m * float(st.get("cpu_budget_s", 60.0)) * per_budget


def _other_stages(cfg: dict, cal_cfg: dict, walls: dict, log: Path, priced: set) -> dict:
    """Job seconds of every other rule of the calibration (``priced``: rules already
    priced): products scaled by the replica-cases they read, builds per network as
    relaxations, relaxation paths by networks, work-precision by its networks, the rest
    as measured."""
    nets, cnets = len(relaxation_networks(cfg)), len(relaxation_networks(cal_cfg))
    stages = {}
    for rule, (n, w) in walls.items():
        if rule in priced or rule in ("all",):
            continue
        scenes = product_scenes(cal_cfg, rule)
        if scenes and replica_cases(cal_cfg, scenes):
            stages[rule] = w * replica_cases(cfg, scenes) / replica_cases(cal_cfg, scenes)
        elif rule == "build_mesh" and job_walls(log, rule):  # per network, as relaxations
            stages[rule], _ = predict_relaxations(cfg, job_walls(log, rule))
        elif rule == "relax_path":
            stages[rule] = w * nets / max(cnets, 1)
        elif rule == "work_precision_network":
            k = len((cfg.get("work_precision") or {}).get("networks", []))
            stages[rule] = w / n * k
        else:
            stages[rule] = w
    return stages


def job_walls(snakemake_log: Path, rule: str) -> dict[str, float]:
    """{network wildcard: wall seconds} of one rule's jobs in a Snakemake log (1 s stamps)."""
    import datetime

    stamp = re.compile(r"^\[(\w{3} \w{3}\s+\d+ [\d:]+ \d{4})\]")
    start, net, out = {}, {}, {}
    ts, cur, jid = None, None, None
    for line in snakemake_log.read_text(errors="replace").splitlines():
        if m := stamp.match(line):
            ts = datetime.datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
        elif m := re.match(r"(?:local)?(?:rule|checkpoint) (\w+):", line):
            cur, jid = m.group(1), None
        elif (m := re.match(r"\s+jobid: (\d+)", line)) and cur == rule:
            jid = m.group(1)
            start[jid] = ts
        elif (m := re.match(r"\s+wildcards: .*network=([\w.-]+)", line)) and jid:
            net[jid] = m.group(1)
        elif (m := re.match(r"Finished jobid: (\d+)", line)) and m.group(1) in net:
            out[net[m.group(1)]] = (ts - start[m.group(1)]).total_seconds()
    return out


def _log_span(log: Path) -> float:
    import datetime

    stamps = re.findall(r"^\[(\w{3} \w{3}\s+\d+ [\d:]+ \d{4})\]", log.read_text(), re.M)
    t = [datetime.datetime.strptime(x, "%a %b %d %H:%M:%S %Y") for x in stamps]
    return (t[-1] - t[0]).total_seconds()


def config_files(path: Path) -> list[Path]:
    """The files a run of ``path`` merges, as ``snakemake --directory DIR --configfile
    path`` does: DIR (the file's folder) ``config.yaml``, then ``path`` itself unless it is
    that file."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(2, "no such config file", str(path))
    base = path.resolve().parent / "config.yaml"
    return [path] if not base.is_file() or base == path.resolve() else [base, path]


def _rate(text: str) -> float:
    import argparse

    try:
        r = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of atom-steps per "
                                         "second") from None
    if not (0 < r < float("inf")):
        raise argparse.ArgumentTypeError(f"{text!r}: the rate must be a positive number")
    return r


def collapse_sources(explicit: Path | None, cal: Path | None) -> list[tuple[str, list]]:
    """The collapse rows halting crumpling jobs are priced from, in the order tried: an
    explicit ``--collapse`` file alone; else the calibration run's crumpling.json (its own
    cases) and then the fixed 60-replica record ``FIXED60``, which knows every network and
    Gamma of the paper's crumpling scenes at 60 replicas."""
    if explicit is not None:
        return [(str(explicit), load_collapse(explicit))]
    out = []
    if cal is not None and (cal / "figures" / "crumpling.json").is_file():
        path = cal / "figures" / "crumpling.json"
        out.append((str(path), load_collapse(path)))
    out.append((str(FIXED60.relative_to(ROOT)), load_collapse(FIXED60)))
    return out


def _priced_counts(rows: list[dict]) -> dict[str, int]:
    """Halting jobs per source that priced them ("in full" for none)."""
    out: dict[str, int] = {}
    for r in rows:
        if r["halting"]:
            key = r["priced_from"] or "in full"
            out[key] = out.get(key, 0) + 1
    return out


def pricing_lines(rows: list[dict], rate: float) -> list[str]:
    """What priced the halting crumpling jobs: per source, its jobs and atom-steps; the
    jobs no source knows, priced at their whole window."""
    halting = [r for r in rows if r["halting"]]
    if not halting:
        return []
    upper = sum(r["upper_bound_atom_steps"] for r in rows)
    out = [f"{len(halting)} halting crumpling jobs (all dynamics at most "
           f"{upper:.3g} atom-steps, {upper / rate / 7200:.2f} h on 2 cores):"]
    for src, n in _priced_counts(rows).items():
        mine = [r for r in halting if (r["priced_from"] or "in full") == src]
        steps = sum(r["atom_steps"] for r in mine)
        how = "priced in full, nothing known of them" if src == "in full" else \
            f"priced from {src}"
        out.append(f"  {n} {how}: {steps:.3g} of "
                   f"{sum(r['upper_bound_atom_steps'] for r in mine):.3g} atom-steps")
    return out


def parse(argv):
    import argparse

    ap = argparse.ArgumentParser(prog="predict_cost.py", description=__doc__.splitlines()[0])
    ap.add_argument("config", type=Path, help="config file (merged onto the config.yaml of "
                                              "its folder, as Snakemake merges it)")
    ap.add_argument("rate", type=_rate, nargs="?", default=None,
                    help="LAMMPS atom-steps per second per core")
    ap.add_argument("--calibrate", default=None, help="results/ of an earlier run")
    ap.add_argument("--workflow", type=Path, default=None, help="a finished run's directory")
    ap.add_argument("--collapse", type=Path, default=None,
                    help="a crumpling.json (alone; default: the calibration run's, then "
                         "the fixed 60-replica record)")
    ap.add_argument("--json", default=None, help="write the prediction here")
    ap.add_argument("--overlay", type=Path, action="append", default=[],
                    help="a further config file merged on top, as a second --configfile "
                         "(repeatable)")
    return ap.parse_args(argv)


@tool("predict_cost.py")
def main(argv=None) -> int:
    a = parse(argv)
    cal = [a.calibrate] if a.calibrate else []
    wf = [a.workflow] if a.workflow else []
    if wf and not cal:
        cal = [str(wf[0] / "results")]
    out_json = [a.json] if a.json else []
    files = config_files(a.config) + list(a.overlay)
    cfg = merged_config(*files)
    if a.rate is not None:
        rate = a.rate
    else:
        res = json.loads((ROOT / "benchmarks/results.json").read_text())
        rate = min(res["throughput"], key=lambda r: abs(r["V"] - 1002))["lammps_atom_steps_per_s"]
    collapse = collapse_sources(a.collapse, Path(cal[0]) if cal else None)
    rows = atom_steps(cfg, collapse)
    total = sum(r["atom_steps"] for r in rows)
    upper = sum(r["upper_bound_atom_steps"] for r in rows)
    for line in pricing_lines(rows, rate):
        print(line)
    print(f"{len(rows)} NVE jobs, {total:.3g} atom-steps; at {rate:.3g} atom-steps/s per "
          f"core: {total / rate / 3600:.2f} core-hours ({total / rate / 7200:.2f} h on 2 cores)")
    big = max(rows, key=lambda r: r["atom_steps"])
    print(f"largest job: {big['scene']}/{big['network']}/{big['case']}: "
          f"{big['atom_steps'] / rate / 60:.1f} min")
    pred = {"config_files": [str(f) for f in files], "nve_jobs": len(rows),
            "atom_steps": total, "atom_steps_per_second": rate,
            "nve_core_seconds": total / rate, "nve_seconds_2cores": total / rate / 2,
            "nve_upper_bound_seconds_2cores": upper / rate / 2,
            "halting_priced": any(r["priced_from"] for r in rows),
            "halting_priced_from": _priced_counts(rows)}
    if cal:
        pred.update(_calibrated(cfg, cal[0], len(rows), pred["nve_seconds_2cores"]))
    pred["total_seconds_2cores"] = pred["nve_seconds_2cores"] + pred.get(
        "relax_seconds_2cores", 0.0)
    print(f"dynamics and relaxations alone: {pred['total_seconds_2cores']:.0f} s on 2 cores")
    if wf:
        w = _whole_workflow(cfg, wf[0], collapse, a.rate)
        pred.update(w, dynamics_and_relaxations_seconds_2cores=pred["total_seconds_2cores"],
                    total_seconds_2cores=w["wall_seconds"])
    print(f"predicted: {pred['total_seconds_2cores']:.0f} s on 2 cores")
    if out_json:
        Path(out_json[0]).write_text(json.dumps(pred, indent=2) + "\n")
    return 0


def _calibrated(cfg: dict, cal: str, n_jobs: int, nve_seconds_2cores: float) -> dict:
    """The prediction's terms priced from an earlier run's ``cal`` (its results/): the NVE
    jobs' fixed cost, the relaxations and the stress-free methods (printed as they go)."""
    fixed, measured = nve_fixed_cost(Path(cal))
    out = dict(nve_fixed_seconds_per_job=fixed, nve_fixed_jobs_measured=measured,
               nve_seconds_2cores=nve_seconds_2cores + fixed * n_jobs / 2)
    print(f"NVE fixed cost: {fixed:.2f} s per job outside the loop (mean of {measured} "
          f"jobs of {cal}): {fixed * n_jobs / 7200:.2f} h on 2 cores")
    secs, guessed = predict_relaxations(cfg, calibration(Path(cal)), calibration_stops(Path(cal)))
    st = cfg.get("stress_free_study") or {}
    methods = len(st.get("methods") or {}) * len(st.get("method_sizes") or []) * float(
        st.get("cpu_budget_s", 60.0))
    print(f"relaxations: {secs / 60:.1f} core-min ({len(guessed)} networks priced from "
          f"the measured per-particle cost of their kind), stress-free methods at most "
          f"{methods / 60:.1f} core-min (their budget): "
          f"{(secs + methods) / 7200:.2f} h on 2 cores")
    out.update(calibration=cal, relaxation_core_seconds=secs, networks_guessed=guessed,
               methods_core_seconds=methods, relax_seconds_2cores=(secs + methods) / 2)
    return out


def _whole_workflow(cfg: dict, run_dir: Path, collapse, rate: float | None) -> dict:
    """:func:`predict_workflow` calibrated on the finished run in ``run_dir`` (its own
    validated config), with its stages printed."""
    import yaml

    cfgs = sorted((run_dir / "results" / "configs").glob("*.yaml"),
                  key=lambda f: f.stat().st_mtime)
    if not cfgs:
        raise UserError(f"--workflow={run_dir}: no results/configs/*.yaml (the config "
                        "the run validated)")
    cal_cfg = yaml.safe_load(cfgs[-1].read_text())  # the run's own validated config
    # a rate given on the command line (the loop rate of an earlier run of this config,
    # whose jobs are larger than the calibration run's) replaces the run's own
    w = predict_workflow(cfg, cal_cfg, run_dir, collapse, rate)
    print(f"\nthe whole workflow, priced from the run in {run_dir} (concurrency "
          f"{w['concurrency']:.2f}, NVE loops at {w['workflow_rate_atom_steps_per_s']:.3g} "
          "atom-steps/s per core):")
    for k, v in sorted(w["stage_job_seconds"].items(), key=lambda kv: -kv[1]):
        if v >= 1:
            print(f"  {k:28s} {v:8.0f} job-s")
    return w


if __name__ == "__main__":
    sys.exit(main())
