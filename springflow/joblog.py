"""Send a workflow job's stdout, stderr and logging to its Snakemake log file.

Kept free of heavy imports so that a script can call it first, before anything that
could fail, and every message of the job ends up in its log.
"""

import logging
import sys


def log_to(path: str) -> None:
    """Redirect this process's stdout, stderr and the logging module to ``path``."""
    fh = open(path, "w", buffering=1)  # noqa: SIM115 - lives as long as the job
    sys.stdout = sys.stderr = fh
    logging.basicConfig(stream=fh, level=logging.INFO)
