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

from peda.errors import CLIError, import_failure
from peda.provenance import os_error_message

#: Modules that define ``add_cli(subparsers)``; each registers one or more subcommands.
STAGE_MODULES = [
    "peda.behavior.cli",
    "peda.rtg",
    "peda.training.cli",
    "peda.collect",
    "peda.variants",
    "peda.d4morl_io",
    "peda.report.dataset_stats",
    "peda.report.curves",
    "peda.evaluate",
    "peda.report.cli",
    "peda.workflow.cli",
    "peda.budget",
    "peda.minari_export",
    "peda.ood",
    "peda.front",
    "peda.reference.cli",
]


class OneLineErrorParser(argparse.ArgumentParser):
    """An argparse parser whose usage errors (unknown choice, missing flag) are one line."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")


class Interrupted(KeyboardInterrupt):
    """SIGTERM, SIGHUP or SIGINT during a stage. A ``KeyboardInterrupt``, so ``except
    Exception`` does not swallow it and every ``finally`` / atomic writer on the way out
    cleans up."""

    def __init__(self, signum: int):
        import signal

        super().__init__(f"signal {signum}")
        self.signum = signum
        self.signame = signal.Signals(signum).name


def _stop_signals() -> tuple:
    """The signals that stop a stage: SIGTERM (Snakemake, DVC, SLURM), SIGHUP (a dropped
    terminal or ssh connection) and SIGINT (Ctrl-C)."""
    import signal

    return tuple(getattr(signal, n) for n in ("SIGTERM", "SIGHUP", "SIGINT") if hasattr(signal, n))


#: The signals a stage received, the first one first: Python ignores an exception raised in
#: a weakref callback or ``__del__``, so a signal landing there would otherwise be lost.
_received: list[int] = []


def _on_later_signal(signum, frame):
    """A signal while the first one unwinds the stage: noted, not raised, so the cleanup
    under way (removing the temporary files) is not cut short."""
    _received.append(signum)


def _on_signal(signum, frame):
    import signal

    _received.append(signum)
    for s in _stop_signals():
        signal.signal(s, _on_later_signal)
    raise Interrupted(signum)


def _end_progress_bars() -> None:
    """Close the live tqdm bars, so a last message starts on a line of its own."""
    tqdm = getattr(sys.modules.get("tqdm"), "tqdm", None)
    for bar in list(getattr(tqdm, "_instances", ())):
        bar.close()


#: The flags (argparse ``dest``) that name what a stage writes ...
OUTPUT_FLAGS = ("out", "out_dir", "plots_dir")
#: ... and what it reads: ``True`` for one artifact (a file, or a directory that is one
#: artifact, such as a model), into which no output may go; ``False`` for a tree of many
#: artifacts, of which only the path itself is refused as an output.
INPUT_FLAGS = {"dataset": True, "datasets": True, "rtg": True, "policy": True, "file": True,
               "behavior_dir": True, "init_from": True, "config": True,
               "eval_dir": False, "models_dir": False}
#: The positional arguments among them, named as the usage line names them.
_POSITIONAL = {"file": "FILE"}


def _flag_paths(args, dests):
    for dest in dests:
        value = getattr(args, dest, None)
        for v in value if isinstance(value, (list, tuple)) else [value]:
            if isinstance(v, str) and v:
                yield _POSITIONAL.get(dest) or f"--{dest.replace('_', '-')}", v


def _refuse_output_over_input(args) -> None:
    """An output flag whose path is an input of the stage, or inside an input artifact,
    is refused before the stage starts (docs/faults.md)."""
    from peda.provenance import refuse_output_over_input

    refuse_output_over_input(
        _flag_paths(args, OUTPUT_FLAGS),
        [(flag, path, artifact) for dest, artifact in INPUT_FLAGS.items()
         for flag, path in _flag_paths(args, [dest])])


def _say(line: str) -> None:
    """The stage's last line on stderr; a terminal that is gone (SIGHUP of a dropped ssh
    connection) does not turn it into another error, the exit status still tells."""
    try:
        print(line, file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass


def _one_line(text) -> str:
    return " ".join(str(text).split())


def run_stage(args, prog: str) -> int:
    """Run ``args.func(args)`` as a stage: every error and signal ends it in one line.

    User errors (:class:`CLIError`, ``FileNotFoundError``, ``ValueError``, ``KeyError``) and
    the operating system's errors (``OSError``: no space left, a read-only file system, ...,
    :func:`peda.provenance.os_error_message`) and ``MemoryError`` exit with status 2; any
    other exception is a bug in peda: one line naming it, status 1. Before the stage runs,
    an output path that resolves to one of its inputs is refused
    (:data:`OUTPUT_FLAGS`, :data:`INPUT_FLAGS`). SIGTERM (how Snakemake, DVC and
    SLURM stop a job), SIGHUP (a dropped connection) and SIGINT (Ctrl-C) unwind the stage,
    so its temporary files are removed (a second signal meanwhile waits for that cleanup),
    then exit with ``128 + signal`` (docs/faults.md).
    """
    import signal
    import threading

    previous = {}
    _received.clear()
    if threading.current_thread() is threading.main_thread():  # signal.signal's requirement
        previous = {s: signal.signal(s, _on_signal) for s in _stop_signals()}
    try:
        _refuse_output_over_input(args)
        status = int(args.func(args) or 0)
        if _received:
            # The signal's exception was swallowed where Python ignores exceptions (a
            # weakref callback, a finaliser) and the stage ran to its end: its outputs are
            # complete, and the exit status still says it was signalled.
            signum = _received[0]
            _say(f"{prog}: interrupted by {signal.Signals(signum).name} as it finished; "
                 f"its outputs are complete")
            return 128 + signum
        return status
    except (CLIError, FileNotFoundError, ValueError, KeyError) as e:
        # Expected user errors: one clear line, no traceback.
        if isinstance(e, FileNotFoundError) and e.filename is not None:
            msg = os_error_message(e)   # an open() of a missing path: name it, say what to do
        else:
            msg = e.args[0] if isinstance(e, KeyError) and e.args else e
        _say(f"{prog}: error: {_one_line(msg)}")
        return 2
    except (SyntaxError, ImportError) as e:
        # Broken or missing code, not bad input: one line naming the file, status 1.
        _say(f"{prog}: error: cannot import {import_failure(e, getattr(e, 'name', None) or '?')}")
        return 1
    except OSError as e:
        # The operating system refused (full disk, read-only or unwritable directory, a
        # file where a directory was meant, too many open files): its cause and what to do.
        _end_progress_bars()
        _say(f"{prog}: error: {os_error_message(e)}")
        return 2
    except MemoryError:
        _end_progress_bars()
        _say(f"{prog}: error: out of memory; give smaller sizes (trajectories, episodes, "
             f"lattice divisions) or run on a machine with more memory")
        return 2
    except KeyboardInterrupt as e:
        signum = getattr(e, "signum", signal.SIGINT)
        name = getattr(e, "signame", "SIGINT")
        _end_progress_bars()
        _say(f"{prog}: interrupted by {name}; stopped before finishing, temporary files "
             f"removed")
        return 128 + int(signum)
    except Exception as e:
        # Not an error the stage anticipated: a bug in peda, still one line and no output.
        _end_progress_bars()
        import traceback

        frames = traceback.extract_tb(e.__traceback__)
        where = f" ({frames[-1].filename}, line {frames[-1].lineno})" if frames else ""
        _say(f"{prog}: error: internal error{where}: {type(e).__name__}: {_one_line(e)}; "
             f"this is a bug in peda, please report it with the command line")
        return 1
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def build_parser() -> argparse.ArgumentParser:
    from peda.version import __version__

    parser = OneLineErrorParser(prog="peda", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"peda {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in STAGE_MODULES:
        importlib.import_module(name).add_cli(sub)
    from peda.workflow.commands import EPILOG, SHORT_FORMS, flags_help

    for stage in SHORT_FORMS.keys() & sub.choices.keys():
        sub.choices[stage].epilog = EPILOG.format(stage=stage, flags=flags_help(stage))
    parser.stage_parsers = sub.choices    # command -> its parser (stage_namespace)
    return parser


def stage_namespace(parser: argparse.ArgumentParser, values: dict) -> argparse.Namespace:
    """What ``parser.parse_args`` would give for the full flags of ``values`` (a stage's
    typed arguments, :func:`peda.workflow.commands.short_call`), made from the values
    themselves: the parser's defaults, then each value under its flag's ``dest``, checked
    against the flag's choices. ``None`` and ``False`` keep the default, as the flag left
    out of the full flags does (:func:`peda.workflow.stages.flags`)."""
    actions = {a.dest: a for a in parser._actions if a.dest != argparse.SUPPRESS}
    ns = argparse.Namespace()
    for dest, a in actions.items():
        if a.default is not argparse.SUPPRESS:
            # argparse types a string default as if it were given on the command line
            typed = isinstance(a.default, str) and callable(a.type)
            setattr(ns, dest, a.type(a.default) if typed else a.default)
    for key, value in parser._defaults.items():   # set_defaults(func=...)
        setattr(ns, key, value)
    for dest, value in values.items():
        a = actions.get(dest)
        if a is None:
            raise CLIError(f"the command has no flag for the argument {dest!r}")
        if value is None or value is False:
            continue
        if a.choices is not None:
            for v in value if isinstance(value, (list, tuple)) else [value]:
                if v not in a.choices:
                    raise CLIError(f"argument {'/'.join(a.option_strings)}: invalid choice: "
                                   f"{v!r} (choose from {', '.join(map(str, a.choices))})")
        setattr(ns, dest, value)
    missing = [a.option_strings[0] for a in actions.values()
               if a.required and getattr(ns, a.dest, None) is None]
    if missing:
        raise CLIError(f"the config gives no {', '.join(missing)}")
    return ns


def _workflow_only_stage(command: str):
    """The stage ``peda COMMAND`` names when it exists only in the workflow form (it runs
    another stage's command under its own protocol, e.g. ``ood-evaluate``); else None."""
    from peda.workflow.stages import STAGES

    stage = STAGES.get(command.replace("-", "_"))
    return stage if stage is not None and stage.cli else None


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        from peda.workflow.commands import short_call

        parser = build_parser()
    except OSError as e:   # the stage modules could not be read (too many open files, ...)
        print(f"peda{' ' + argv[0] if argv else ''}: error: {os_error_message(e)}",
              file=sys.stderr)
        return 2
    try:
        # The workflow form `peda STAGE --config C ...`: the stage's typed arguments.
        call = short_call(argv)
        if call is not None:
            from peda.workflow.stages import by_command

            # A stage may run another stage's command (its `cli`), e.g. ood-evaluate.
            command = by_command(call[0]).cli_command
            if command not in parser.stage_parsers:
                raise CLIError(f"stage {call[0]} has no command (a module of "
                               f"peda.cli.STAGE_MODULES adds it)")
            args = stage_namespace(parser.stage_parsers[command], call[1])
            args.command = command
    except (CLIError, FileNotFoundError, ValueError) as e:
        print(f"peda {argv[0]}: error: {e}", file=sys.stderr)
        return 2
    if call is None:
        workflow_only = _workflow_only_stage(argv[0] if argv else "")
        if workflow_only is not None:
            flags = " ".join(f"--{w} {w.upper()}" for w in workflow_only.wildcards)
            print(f"peda {argv[0]}: error: a workflow form of `peda {workflow_only.cli}`, run "
                  f"as `peda {argv[0]} --config CONFIG {flags}` (docs/workflow.md); without a "
                  f"config, call `peda {workflow_only.cli}`", file=sys.stderr)
            return 2
        try:
            args = parser.parse_args(argv)
        except SystemExit as e:  # --help, --version, or a usage error already printed
            return e.code if isinstance(e.code, int) else 2
    return run_stage(args, f"peda {args.command}")


if __name__ == "__main__":
    sys.exit(main())
