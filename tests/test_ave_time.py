"""The reader of ``fix ave/time ... mode vector`` files: every value as the file prints it,
and each kind of damaged file refused with the fault named."""

import numpy as np
import pytest

from springflow.lammps.outputs import read_ave_time_vector

HEAD = ("# Time-averaged data for fix energies\n# TimeStep Number-of-rows\n"
        "# Row c_ke_replica c_pe_replica\n")


def _write(path, blocks, rng):
    """A file as fix ave/time writes it: ``blocks`` blocks of 3 rows, 2 columns."""
    lines, values = [], rng.standard_normal((blocks, 3, 2)) * 10.0 ** rng.integers(
        -20, 5, (blocks, 3, 2))
    for b in range(blocks):
        lines.append(f"{b * 5} 3\n")
        lines += [f"{r + 1} {values[b, r, 0]:.16e} {values[b, r, 1]:.16e}\n" for r in range(3)]
    path.write_text(HEAD + "".join(lines))
    return lines


def _direct(path):
    """The file parsed here, token by token: (steps, values (T, rows, columns))."""
    rows = [ln.split() for ln in path.read_text().splitlines() if not ln.startswith("#")]
    steps, blocks, i = [], [], 0
    while i < len(rows):
        n = int(rows[i][1])
        steps.append(int(rows[i][0]))
        blocks.append([[float(t) for t in r[1:]] for r in rows[i + 1:i + 1 + n]])
        i += 1 + n
    return np.array(steps), np.array(blocks)


def test_every_value_is_read_as_printed(tmp_path):
    path = tmp_path / "energies.txt"
    _write(path, 200, np.random.default_rng(1))
    steps, values = read_ave_time_vector(path)
    want_steps, want = _direct(path)
    assert np.array_equal(steps, want_steps) and steps.dtype.kind == "i"
    assert values.shape == (200, 3, 2)
    assert np.array_equal(values.view(np.int64), want.view(np.int64))  # bit for bit


def _drop_value(lines):
    lines[6] = lines[6].rsplit(" ", 1)[0] + "\n"


def _truncate(lines):
    del lines[-1]


def _nan(lines):
    lines[5] = "2 nan 1.0\n"


def _letters(lines):
    lines[9] = "2 1.0e+00 1.0x+00\n"


def _bad_header(lines):
    lines[4] = "5\n"


@pytest.mark.parametrize("damage, match", [
    (_drop_value, "row in block at step 5"), (_truncate, "truncated file"),
    (_nan, "non-finite value"), (_letters, "corrupt row"),
    (_bad_header, "malformed block header")])
def test_a_damaged_file_is_refused_with_its_fault(tmp_path, damage, match):
    path = tmp_path / "energies.txt"
    lines = _write(path, 20, np.random.default_rng(2))
    damage(lines)
    path.write_text(HEAD + "".join(lines))
    with pytest.raises(ValueError, match=match):
        read_ave_time_vector(path)


def test_an_empty_file_is_refused(tmp_path):
    path = tmp_path / "energies.txt"
    path.write_text(HEAD)
    with pytest.raises(ValueError, match="no data"):
        read_ave_time_vector(path)
