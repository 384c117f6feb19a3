"""The short, config-driven form of every stage command.

``peda STAGE --config C [--method M] [--dataset NAME] [--env ENV] [--seeds S ...]`` reads
the workflow config and calls the stage with the typed arguments that its record in
:mod:`peda.workflow.stages` resolves through :class:`peda.workflow.plan.Plan` (paths, the
protocol, a method's layered hyperparameters): :func:`short_call` gives them to
``peda.cli.main``, which calls the stage's function with them; no command line is written
and parsed again. Snakemake and DVC both run this short form, so a config edit changes no
command line in ``dvc.yaml`` or a rule; what changed is tracked as Snakemake ``params``
(the full flags, :func:`resolved_args`, written from the same typed arguments) and DVC
``params`` (the config keys).
"""

from __future__ import annotations

import argparse
import shlex
from collections.abc import Mapping

from peda.workflow.stages import STAGES, flags


class _ShortForms(Mapping):
    """stage command -> (selection flags it takes besides --config, the resolver
    ``(plan, namespace) -> typed arguments``), read from :data:`peda.workflow.stages.STAGES`,
    so that a registered stage has the short form at once."""

    def _stages(self):
        return {s.command: s for s in STAGES.values()}

    def __getitem__(self, command):
        st = self._stages()[command]
        return st.wildcards, lambda plan, ns: st.resolve(plan, **st.select(plan, vars(ns)))

    def __iter__(self):
        return iter(self._stages())

    def __len__(self):
        return len(STAGES)


SHORT_FORMS = _ShortForms()


def method_stages() -> frozenset[str]:
    """The stage commands that train or evaluate a method: only they need the method checks
    of :func:`peda.workflow.config.check_semantics` (and the torch import those cost)."""
    return frozenset(s.command for s in STAGES.values() if s.method)


METHOD_STAGES = method_stages()

EPILOG = ("Workflow form: peda {stage} --config CONFIG{flags} resolves every other flag from "
          "the workflow config (docs/workflow.md); the jobs of Snakemake and DVC run it.")


def flags_help(stage: str) -> str:
    names = SHORT_FORMS[stage][0]
    out = ""
    for n in names:
        out += (" [--seeds S ...]" if n == "seeds" else " [--ablation NAME]"
                if n == "ablation" else f" --{n} {n.upper()}")
    return out


def short_parser(stage: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=f"peda {stage}", description=EPILOG.format(
        stage=stage, flags=flags_help(stage)))
    p.add_argument("--config", required=True, help="workflow config (YAML)")
    for n in SHORT_FORMS[stage][0]:
        if n == "seeds":
            p.add_argument("--seeds", type=int, nargs="+", default=None,
                           help="training seeds (default: the config's seeds)")
        elif n == "ablation":
            p.add_argument("--ablation", default=None, metavar="NAME",
                           help="the tables of this ablation of the config (its `ablations:` "
                                "block) instead of the main ones")
        elif n == "dataset":
            p.add_argument("--dataset", required=True, metavar="NAME",
                           help="dataset name, e.g. MO-Hopper-v2_200_expert_uniform")
        else:
            p.add_argument(f"--{n}", required=True)
    return p


def stage_args(stage: str, plan, **selection) -> dict:
    """The typed arguments of one job (:attr:`peda.workflow.stages.Stage.resolve`)."""
    names, resolve = SHORT_FORMS[stage]
    ns = argparse.Namespace(**{n: selection.get(n) for n in names})
    return resolve(plan, ns)


def resolved_args(stage: str, plan, **selection) -> str:
    """The full flags of one job (what Snakemake records as its params), written from its
    typed arguments."""
    return flags(stage_args(stage, plan, **selection))


def short_command(stage: str, config_path: str, **selection) -> str:
    """``peda STAGE --config C ...``: the command line of a Snakemake or DVC job."""
    out = f"peda {stage} --config {shlex.quote(str(config_path))}"
    for n in SHORT_FORMS[stage][0]:
        v = selection.get(n)
        if v is None:
            continue
        out += f" --seeds {' '.join(map(str, v))}" if n == "seeds" else f" --{n} {v}"
    return out


def short_call(argv: list[str]) -> tuple[str, dict] | None:
    """``[stage, --config, C, ...]`` -> ``(stage, its job's typed arguments)``; None for any
    other argv (a full-flag command, another subcommand)."""
    if not argv or argv[0] not in SHORT_FORMS or "--config" not in argv[1:] and \
            not any(a.startswith("--config=") for a in argv[1:]):
        return None
    from peda.workflow.plan import Plan

    stage = argv[0]
    args = short_parser(stage).parse_args(argv[1:])
    plan = Plan.from_file(args.config, check_methods=stage in method_stages())
    return stage, SHORT_FORMS[stage][1](plan, args)
