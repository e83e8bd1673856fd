"""One error convention for springflow's command-line tools.

A user error (a missing file, a folder that is not a results tree, a file changed after it
was written, a bad value) ends a tool with one line on stderr, ``<tool>: <problem>; <fix>``,
and exit status 2; no traceback. A closed pipe (``springflow.runtable | head``) ends it
quietly with status 0. Anything else is a bug and keeps its traceback.
"""

from __future__ import annotations

import functools
import os
import sys


class UserError(Exception):
    """A problem the user can fix, said in one line (what is wrong, then what to do)."""


def user_errors():
    """The exceptions a tool reports as one line."""
    import yaml

    from .io import CorruptFile

    return (UserError, CorruptFile, OSError, ValueError, yaml.YAMLError)


def tool(prog: str):
    """Decorate a tool's ``main(argv) -> int`` with the convention above."""
    def wrap(main):
        @functools.wraps(main)
        def run(argv=None) -> int:
            try:
                return main(argv)
            except BrokenPipeError:
                _quiet_stdout()
                return 0
            except KeyboardInterrupt:
                print(f"{prog}: interrupted", file=sys.stderr)
                return 130
            except user_errors() as exc:
                print(f"{prog}: {one_line(exc)}", file=sys.stderr)
                return 2
        return run
    return wrap


def one_line(exc: BaseException) -> str:
    """An exception's message on one line (its first line, where a library gave more)."""
    if isinstance(exc, FileNotFoundError) and exc.filename:
        return f"{exc.filename}: no such file or folder"
    text = str(exc).strip() or type(exc).__name__
    return " ".join(text.split("\n")[0].split())


def _quiet_stdout() -> None:
    """After a broken pipe: point stdout at /dev/null, so that Python's flush at exit does
    not raise again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
