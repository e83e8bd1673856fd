"""How long a workflow run took and how many jobs it ran, measured from its own files
(the newest complete Snakemake log under ``.snakemake/log/``), and the README's sentence
that states them.

    python -m springflow.runstats [WORKDIR] [--readme README.md]

``--readme`` rewrites the text between ``<!-- measured-run -->`` and
``<!-- /measured-run -->`` in that file (nothing else), so the README's job count and
time are the last measured run's, never typed by hand.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

BEGIN, END = "<!-- measured-run -->", "<!-- /measured-run -->"
_STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$", re.M)
_DONE = re.compile(r"^(\d+) of (\d+) steps \(100%\) done$", re.M)


@dataclass(frozen=True)
class RunStats:
    """A finished run: ``jobs`` it ran, ``wall_seconds`` from its first job's start to its
    last job's end (s), the log it was read from (relative to the workdir) and the date."""

    jobs: int
    wall_seconds: float
    log: str
    date: str

    def sentence(self) -> str:
        m, s = divmod(round(self.wall_seconds), 60)
        return (f"The last measured default run ran {self.jobs} jobs in {m} min {s} s on "
                f"2 cores ({self.date}; from `{self.log}`, by `python -m springflow.runstats "
                ". --readme README.md`).")


def read_log(path: Path) -> tuple[int, float] | None:
    """(jobs, wall seconds) of one Snakemake log, or None if the run did not finish."""
    text = path.read_text(errors="replace")
    done = _DONE.findall(text)
    stamps = [datetime.strptime(" ".join(s.split()), "%a %b %d %H:%M:%S %Y")
              for s in _STAMP.findall(text)]
    if not done or len(stamps) < 2:
        return None
    jobs, total = map(int, done[-1])
    return total, (stamps[-1] - stamps[0]).total_seconds()


def measure(workdir: str | Path = ".") -> RunStats:
    """The newest finished run's numbers; ValueError if the workdir has none."""
    workdir = Path(workdir)
    logs = sorted((workdir / ".snakemake" / "log").glob("*.snakemake.log"), reverse=True)
    for log in logs:
        got = read_log(log)
        if got and got[0] > 1:  # a run of the workflow, not of one target
            stamp = datetime.strptime(log.name.split(".")[0], "%Y-%m-%dT%H%M%S")
            return RunStats(got[0], got[1], str(log.relative_to(workdir)),
                            stamp.strftime("%Y-%m-%d"))
    raise ValueError(f"workdir {str(workdir)!r}: no finished Snakemake run under "
                     ".snakemake/log/")


def rewrite(readme: Path, stats: RunStats) -> str:
    """``readme``'s text with the measured-run block replaced by ``stats``' sentence."""
    text = readme.read_text()
    if text.count(BEGIN) != 1 or text.count(END) != 1:
        raise ValueError(f"readme {str(readme)!r}: needs one {BEGIN} ... {END} block")
    a, b = text.index(BEGIN) + len(BEGIN), text.index(END)
    return text[:a] + stats.sentence() + text[b:]


def main(argv: list[str] | None = None) -> int:
    import argparse

    from .io import write_text

    ap = argparse.ArgumentParser(prog="python -m springflow.runstats", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="?", default=".")
    ap.add_argument("--readme", type=Path)
    args = ap.parse_args(argv)
    try:
        stats = measure(args.workdir)
        if args.readme:
            write_text(args.readme, rewrite(args.readme, stats))
    except (ValueError, OSError) as exc:
        print(f"springflow.runstats: {exc}", file=sys.stderr)
        return 2
    print(stats.sentence())
    return 0


if __name__ == "__main__":
    sys.exit(main())
