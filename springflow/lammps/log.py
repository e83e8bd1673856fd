"""Parsing LAMMPS logs: thermo tables and springflow's own result lines."""

from __future__ import annotations

import re

import numpy as np


def thermo_blocks(log_text: str) -> list[dict[str, np.ndarray]]:
    """Thermo tables of a LAMMPS log, one dict {column: values} per run or minimize.

    Raises
    ------
    ValueError
        If a table holds NaN or inf.
    """
    blocks = []
    lines = log_text.splitlines()
    i = 0
    while i < len(lines):
        if lines[i].split()[:1] == ["Step"]:
            cols = lines[i].split()
            rows = []
            i += 1
            while i < len(lines) and not lines[i].startswith("Loop time"):
                toks = lines[i].split()
                if len(toks) == len(cols):
                    try:
                        rows.append([float(t) for t in toks])
                    except ValueError:
                        pass  # a message line that happens to have as many words
                i += 1
            arr = np.array(rows, float).reshape(-1, len(cols))
            if not np.all(np.isfinite(arr)):
                bad = np.argwhere(~np.isfinite(arr))[0]
                raise ValueError(f"thermo output holds {arr[bad[0], bad[1]]} in column "
                                 f"{cols[bad[1]]} at step {arr[bad[0], 0]:.0f}")
            blocks.append({c: arr[:, k] for k, c in enumerate(cols)})
        i += 1
    return blocks


def result_values(log_text: str, tag: str = "SPRINGFLOW") -> dict[str, float]:
    """Values printed by the input scripts as ``SPRINGFLOW key value key value ...``."""
    out: dict[str, float] = {}
    for m in re.finditer(rf"^{tag} (.+)$", log_text, re.M):
        toks = m.group(1).split()
        for k, v in zip(toks[::2], toks[1::2], strict=False):
            out[k] = float(v)
    return out


def stopping_criteria(log_text: str) -> list[str]:
    """The 'Stopping criterion' of every minimize in the log."""
    return re.findall(r"Stopping criterion = (.+)", log_text)


HALT = re.compile(r"^Fix halt condition (?:for fix-id (\S+) )?met", re.M | re.I)
"""What LAMMPS prints when a ``fix halt`` stops a run ("Fix halt condition for fix-id
collapsed met on step 8200 with value ..."; older versions: "Fix halt condition met")."""


def halt_fired(log_text: str, fix_id: str | None = None) -> bool:
    """Whether a ``fix halt`` (with ``fix_id``, that one) stopped the run."""
    return any(fix_id is None or m.group(1) == fix_id for m in HALT.finditer(log_text))


def loop_time(log_text: str, every: bool = False) -> float:
    """The first "Loop time of" of a LAMMPS log, or with ``every`` their sum (a run in
    segments), s (nan without one)."""
    times = [float(line.split()[3]) for line in log_text.splitlines()
             if line.startswith("Loop time of")]
    if not times:
        return float("nan")
    return float(sum(times)) if every else times[0]


class ProgressReporter:
    """Prints a line of progress (step, time, percent, energy error so far) from the
    latest thermo row of a running NVE log, to stdout (a workflow job's log)."""

    def __init__(self, steps: int, label: str = "", minimum_energy: float = 0.0):
        self.steps, self.label, self.last = steps, label, -1
        self.minimum_energy = minimum_energy

    def __call__(self, log_text: str) -> None:
        lines = log_text.splitlines()
        head = max((i for i, ln in enumerate(lines) if ln.split()[:2] == ["Step", "Time"]),
                   default=None)
        if head is None:
            return
        cols = lines[head].split()
        rows = []
        for ln in lines[head + 1:]:
            parts = ln.split()
            if len(parts) != len(cols):
                break
            try:
                rows.append([float(v) for v in parts])
            except ValueError:
                break
        if not rows or "TotEng" not in cols or int(rows[-1][0]) == self.last:
            return
        step, t = int(rows[-1][0]), rows[-1][1]
        E = [r[cols.index("TotEng")] for r in rows]
        above = E[0] - self.minimum_energy
        err = max(abs(e - E[0]) for e in E) / abs(above) if above else float("nan")
        self.last = step
        print(f"progress {self.label}: step {step} of {self.steps} "
              f"({100.0 * step / self.steps:.1f}%), t = {t:g} tau0, energy error so far "
              f"{err:.2e}", flush=True)
