"""The ``peda`` command line: one subcommand per workflow stage.

Each stage module contributes its own subcommand through ``add_cli(subparsers)``; the
modules are imported only when their command runs (or for ``--help``), so ``peda collect``
does not pay for importing stable-baselines3. To add a stage, add its module to
:data:`STAGE_MODULES`.
"""

from __future__ import annotations

import argparse
import importlib
import sys

#: Modules that define ``add_cli(subparsers)``; each registers one or more subcommands.
STAGE_MODULES = [
    "peda.behavior.cli",
    "peda.train",
    "peda.collect",
    "peda.variants",
    "peda.d4morl_io",
    "peda.report.dataset_stats",
    "peda.evaluate",
    "peda.report.cli",
    "peda.workflow",
]


class CLIError(Exception):
    """A user error: printed as one line, exit status 2."""


def build_parser() -> argparse.ArgumentParser:
    from peda import __version__

    parser = argparse.ArgumentParser(prog="peda", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"peda {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in STAGE_MODULES:
        importlib.import_module(name).add_cli(sub)
    from peda.workflow.commands import EPILOG, SHORT_FORMS, flags_help

    for stage in SHORT_FORMS.keys() & sub.choices.keys():
        sub.choices[stage].epilog = EPILOG.format(stage=stage, flags=flags_help(stage))
    return parser


def main(argv: list[str] | None = None) -> int:
    from peda.workflow.commands import expand

    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    try:
        # The workflow form `peda STAGE --config C ...` becomes the stage's full flags.
        argv = expand(argv)
    except (FileNotFoundError, ValueError) as e:
        print(f"peda {argv[0]}: error: {e}", file=sys.stderr)
        return 2
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (CLIError, FileNotFoundError, ValueError, KeyError) as e:
        # Expected user errors: one clear line, no traceback.
        msg = e.args[0] if isinstance(e, KeyError) and e.args else e
        print(f"peda {args.command}: error: {msg}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
