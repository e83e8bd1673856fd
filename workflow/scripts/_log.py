"""Send a script's stdout/stderr to its Snakemake log file."""

import logging
import sys


def to_log(snakemake):
    fh = open(snakemake.log[0], "w")  # noqa: SIM115 - lives as long as the script
    sys.stdout = sys.stderr = fh
    logging.basicConfig(stream=fh, level=logging.INFO)
