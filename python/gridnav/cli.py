"""The `gridnav` command line (also `python -m gridnav`).

Each sub-command lives in `gridnav.commands.<name>` and provides `register(subparsers)`, which adds
its parser and sets `func(args) -> int` as the handler.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from typing import List, Optional

# Sub-command modules, in the order `gridnav --help` lists them.
COMMANDS = ["plan", "simulate", "reproduce", "sweep", "experiment", "bench", "demo"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="gridnav", description="Robot path planning on occupancy grids.")
    from . import __version__

    parser.add_argument("--version", action="version", version=f"gridnav {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"gridnav.commands.{name}").register(sub)
    return parser


def main(argv: Optional[List[str]] = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except (FileNotFoundError, IsADirectoryError, ValueError, TypeError) as exc:
        print(f"gridnav {args.command}: error: {exc}", file=sys.stderr)
        return 2
