"""The command line: a thin layer over the library API.

Each command lives in its own module exposing ``register(subparsers)``; the
module's ``run(args)`` returns an exit code. Bad input (Pn2plcError) prints one
line on stderr and exits 2; anything else is a bug and exits 1. SIGINT exits
130 and SIGTERM 143 (128 + the signal, as a shell reports a killed process),
both after the output files being written have been removed.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import signal
import sys
import threading

from pn2plc import __version__
from pn2plc.errors import Pn2plcError

# Command modules, in the order `pn2plc --help` lists them.
COMMANDS = ("check", "simulate", "imports", "synthesize", "analyze", "generate",
            "verify", "export", "st", "cell")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="pn2plc",
        description="Petri-net coordination logic to IEC 61131-3 code, proven equal to the net.",
    )
    parser.add_argument("--version", action="version", version=f"pn2plc {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"pn2plc.cli.{name}").register(sub)
    return parser



class Terminated(BaseException):
    """SIGTERM, raised where the program is, so that open output files are cleaned up as on SIGINT.

    A BaseException like KeyboardInterrupt: no ``except Exception`` may swallow it."""


def _raise_terminated(signum, frame):
    raise Terminated()


@contextlib.contextmanager
def _sigterm_raises():
    """SIGTERM raises Terminated while a command runs (main thread only: signals need it)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def main(argv=None) -> int:
    with _sigterm_raises():
        return _main(argv)


def _main(argv) -> int:
    try:
        # first of all: libraries imported by the parser read it at import time and crash on bad values
        from pn2plc.source_date import source_date

        source_date()
        parser = build_parser()
        args = parser.parse_args(argv)
        if not getattr(args, "run", None):
            parser.print_help()
            return 2
        return int(args.run(args) or 0)
    except Pn2plcError as error:
        print(f"pn2plc: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("pn2plc: interrupted", file=sys.stderr)
        return 130
    except Terminated:
        print("pn2plc: terminated", file=sys.stderr)
        return 143
    except BrokenPipeError:
        return 0
    except Exception as error:  # a bug: say so plainly, keep the detail for a report
        import traceback

        detail = traceback.format_exc(limit=-3)
        print(f"pn2plc: internal error: {type(error).__name__}: {error}\n"
              f"Please report it with the input file. Detail:\n{detail}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
