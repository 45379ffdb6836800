"""The `landinggear` command line: one sub-command per module."""

from __future__ import annotations

import argparse
import importlib
import sys

# sub-command modules, in the order `--help` lists them; each has register(subparsers)
COMMANDS = [
    "landinggear.check",
    "landinggear.simulate",
    "landinggear.build",
    "landinggear.run",
    "landinggear.sweep",
    "landinggear.robust",
    "landinggear.cosim",
    "landinggear.linearize",
    "landinggear.plot",
    "landinggear.validate",
    "landinggear.conform",
    "landinggear.bench",
]


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="landinggear",
        description="Build, run, sweep, co-simulate and validate the LandingGear Modelica library's models.",
        epilog="Example: landinggear run LandingGear.Examples.DropTest --set sinkSpeed=3.5 --json drop.json",
    )
    from . import __version__

    p.add_argument("--version", action="version", version=f"landinggear {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        try:
            mod = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:
                continue
            raise
        mod.register(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    p = parser()
    args = p.parse_args(argv)
    if not getattr(args, "func", None):
        p.print_help()
        return 1
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
