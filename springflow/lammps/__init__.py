"""LAMMPS: data files, input scripts (``lammps_inputs/``), running ``lmp``, parsing logs."""

from .datafile import DataFile, read_data, write_data
from .log import result_values, stopping_criteria, thermo_blocks
from .runner import (
    INPUTS_DIR,
    LammpsError,
    LammpsNotFound,
    LammpsRun,
    find_lmp,
    lammps_env,
    run_lammps,
    wheel_binary,
)

__all__ = [
    "INPUTS_DIR", "DataFile", "LammpsError", "LammpsNotFound", "LammpsRun", "find_lmp",
    "lammps_env", "read_data", "result_values", "run_lammps", "stopping_criteria",
    "thermo_blocks", "wheel_binary", "write_data",
]
