"""The sequential crumpling design replayed on a fixed design's collapse times.

    python benchmarks/sequential_replay.py [CRUMPLING_JSON] [--batch 15] [--precision 0.05]
        [--retire-every 10] [--json PATH]

A sequential case runs the first replicas of the fixed design (the same seeds), so its
readings are those of a prefix of the fixed design's replicas: this cuts every collapse row
of a ``crumpling.json`` made with the fixed design (by default the fixed 60-replica record
``benchmarks/data/fixed60-crumpling-collapse.json.gz``, collapse_data.FIXED60) to the
replicas :func:`springflow.analysis.sequential.replicas_needed` says the design would have
run, and recomputes what the crumpling claims read from both: the regular/amorphous Gamma_c
ratio where tau_c diverges (with its bootstrap interval and each family's), the logistic
Gamma_c per family, and tau_c of (7,0) at Gamma 0.13 and 0.16 (mean duration and its
standard error). The atom-time of each design is V x sum over replicas of
min(tau_c + retire_every / 2, window) (retired replicas stop at the first check after their
collapse), the censored ones the whole window.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
from collapse_data import FIXED60, load_collapse  # noqa: E402

from springflow.analysis import crumpling as cr  # noqa: E402
from springflow.analysis.gamma_c import equal_prefix, family_ratio, first_replicas, gamma_c_readings  # noqa: E402
from springflow.analysis.sequential import replicas_needed  # noqa: E402


def atom_time(row: dict, n: int, retire_every: float) -> float:
    rd = row["tau_c_by_reading"][cr.deepest_reading(row["tau_c_by_reading"])]
    t = np.asarray(rd["times"][:n], float)
    ok = ~np.asarray(rd["censored"][:n], bool)
    w = float(row["window"])
    return float(row["V"] * np.where(ok, np.minimum(t + retire_every / 2, w), w).sum())


def readings(rows: list[dict]) -> dict:
    """What the crumpling claims read from ``rows``."""
    deep = cr.deepest_reading(rows[0]["tau_c_by_reading"])
    fr = family_ratio(rows, deep)
    out = {"gamma_c_ratio": {k: fr.get(k) for k in ("ratio", "low", "high", "mc_interval")},
           "family_interval": fr.get("family_interval"),
           "family_mc_interval": fr.get("family_mc_interval"),
           "family_gamma_c": fr.get("family_gamma_c"), "half_collapsed": {}, "tau_c": {}}
    for fam in ("regular", "amorphous"):
        sel = equal_prefix([r for r in rows if r["family"] == fam])
        h = gamma_c_readings(sel, deep)["half_collapsed"]
        out["half_collapsed"][fam] = {k: h[k] for k in ("gamma_c", "low", "high")}
    for r in rows:
        if r["name"] == "regular_p7_q0" and round(r["gamma"], 6) in (0.13, 0.16):
            rd = r["tau_c_by_reading"][deep]
            d = cr.duration_mean(rd["times"], [not x for x in rd["censored"]], rd["window"])
            out["tau_c"][f"{r['gamma']:g}"] = {"mean": d["mean"], "sem": d["sem"],
                                               "replicas": d["replicas"]}
    return out


def replay(collapse: list[dict], batch: int, precision: float,
           retire_every: float) -> dict:
    cases, seq_rows, fixed_cost, seq_cost = [], [], 0.0, 0.0
    for row in collapse:
        rd = row["tau_c_by_reading"][cr.deepest_reading(row["tau_c_by_reading"])]
        R = len(rd["times"])
        n, d = replicas_needed(rd["times"], [not x for x in rd["censored"]], R, batch,
                               precision)
        seq_rows.append(first_replicas(row, n))
        fixed_cost += atom_time(row, R, retire_every)
        seq_cost += atom_time(row, n, retire_every)
        cases.append({"network": row["name"], "gamma": row["gamma"], "fixed": R,
                      "sequential": n, "reason": d.reason})
    return {"batch": batch, "precision": precision, "cases": cases,
            "atom_time_fixed": fixed_cost, "atom_time_sequential": seq_cost,
            "atom_time_ratio": seq_cost / fixed_cost,
            "fixed": readings(collapse), "sequential": readings(seq_rows)}


def _iv(x: dict) -> str:
    v = "none" if x.get("gamma_c") is None else f"{x['gamma_c']:.4f}"
    return v + ("" if x.get("low") is None else f" [{x['low']:.4f}, {x['high']:.4f}]")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("crumpling", type=Path, nargs="?", default=FIXED60)
    ap.add_argument("--batch", type=int, default=15)
    ap.add_argument("--precision", type=float, default=0.05)
    ap.add_argument("--retire-every", type=float, default=10.0)
    ap.add_argument("--json", type=Path)
    a = ap.parse_args(argv)
    collapse = load_collapse(a.crumpling)
    out = replay(collapse, a.batch, a.precision, a.retire_every)
    f, s = out["fixed"], out["sequential"]
    print(f"batch {a.batch}, precision {a.precision:g}: atom-time "
          f"{out['atom_time_sequential']:.3e} of {out['atom_time_fixed']:.3e} "
          f"({out['atom_time_ratio']:.1%}); replicas {sum(c['sequential'] for c in out['cases'])}"
          f" of {sum(c['fixed'] for c in out['cases'])}")

    def width(x):
        return None if x.get("low") is None else x["high"] - x["low"]

    g, h = f["gamma_c_ratio"], s["gamma_c_ratio"]
    print(f"  Gamma_c ratio (divergence): fixed {g['ratio']:.4f} [{g['low']:.4f}, "
          f"{g['high']:.4f}]  sequential {h['ratio']:.4f} [{h['low']:.4f}, {h['high']:.4f}]"
          f"  width x{width(h) / width(g):.2f}")
    for fam in ("regular", "amorphous"):
        a_, b_ = f["family_interval"][fam], s["family_interval"][fam]
        print(f"  Gamma_c {fam} (divergence) interval: fixed [{a_[0]:.4f}, {a_[1]:.4f}]  "
              f"sequential [{b_[0]:.4f}, {b_[1]:.4f}]  width x"
              f"{(b_[1] - b_[0]) / (a_[1] - a_[0]):.2f}")
        a_, b_ = f["half_collapsed"][fam], s["half_collapsed"][fam]
        print(f"  Gamma_c {fam} (half collapsed): fixed {_iv(a_)}  sequential {_iv(b_)}"
              + (f"  width x{width(b_) / width(a_):.2f}" if width(a_) and width(b_) else ""))
    for k in f["tau_c"]:
        a_, b_ = f["tau_c"][k], s["tau_c"][k]
        print(f"  tau_c (7,0) Gamma {k}: fixed {a_['mean']:.0f} +- {a_['sem']:.0f} "
              f"({a_['replicas']})  sequential {b_['mean']:.0f} +- {b_['sem']:.0f} "
              f"({b_['replicas']})  sem x{b_['sem'] / a_['sem']:.2f}")
    if a.json:
        a.json.write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
