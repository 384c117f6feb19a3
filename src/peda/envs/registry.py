"""The environment registry: one module per environment, one :func:`register_env` call each.

An environment is a plug-in, like a method (``docs/tutorials/add-environment.md``): its
module declares everything the benchmark knows about it (the :class:`~peda.envs.tasks.Task`:
observations, objectives, termination, reset noise; the MuJoCo model and its edits; the
behaviour-training settings; the paper's table scales and numbers) and registers it. The id
lists (``peda.vocab.ENV_IDS``), the config check, the DAG and the tables read this registry.

:func:`discover` imports, in this order,

* the modules of ``peda.envs.d4morl`` (the six D4MORL environments), by module name;
* the modules of the entry-point group ``peda.envs`` (an installed package's environments);
* the modules named in the environment variable ``PEDA_ENV_MODULES`` (comma-separated
  importable names: a module of your own, without packaging it).

Registration order is table order. Nothing here loads MuJoCo: ``peda.vocab``, and through
it the Snakemake wildcard constraints and the CLI's choices, read the ids from this module.
"""

from __future__ import annotations

import importlib
import os
import sys
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Callable, Mapping

from peda.envs.tasks import Task

#: Every episode (collection, evaluation) is cut after this many steps (PGMORL, D4MORL).
MAX_EPISODE_STEPS = 500
#: The package holding the six D4MORL environments, one module each.
BUILTIN_PACKAGE = "peda.envs.d4morl"
#: Entry-point group an installed package registers its environment modules under.
ENTRY_POINT_GROUP = "peda.envs"
#: Environment variable naming further environment modules (comma-separated).
MODULES_VAR = "PEDA_ENV_MODULES"
#: The columns of the paper's hypervolume tables (Zhu et al. 2023, Tables 1-2, High-H).
PAPER_COLUMNS = ("B", "MODT(P)", "MORvS(P)", "BC(P)", "CQL(P)", "MODT", "MORvS", "BC", "CQL")


def _frozen(mapping) -> Mapping:
    return MappingProxyType(dict(mapping or {}))


@dataclass(frozen=True)
class EnvSpec:
    """One registered environment (see :func:`register_env` for the fields)."""

    task: Task
    label: str
    asset: str
    edit_model: Callable | None = None
    behavior: Mapping = field(default_factory=dict)
    behavior_runs: Mapping = field(default_factory=dict)
    amateur_random_actions: bool = False
    hv_scale: float = 1.0
    sparsity_scale: float = 1.0
    paper_hypervolume: Mapping = field(default_factory=dict)
    behavior_target: float | None = None
    module: str = ""

    @property
    def env_id(self) -> str:
        return self.task.env_id


#: Registered environments by id, in registration order.
ENVS: dict[str, EnvSpec] = {}
#: Environment modules that failed to import: module -> one-line reason.
BROKEN: dict[str, str] = {}
_discovered = False


def register_env(task: Task, *, label: str, asset: str, edit_model: Callable | None = None,
                 behavior: Mapping | None = None, behavior_runs: Mapping | None = None,
                 amateur_random_actions: bool = False, hv_scale: float = 1.0,
                 sparsity_scale: float = 1.0, paper_hypervolume: Mapping | None = None,
                 behavior_target: float | None = None) -> EnvSpec:
    """Register the environment ``task.env_id``.

    * ``label``: its short name in tables and plots;
    * ``asset``: the MJCF file its model starts from: a file name among gymnasium's bundled
      MuJoCo assets, or an absolute path to a file of your own;
    * ``edit_model(root)``: edits of that XML tree (an ``xml.etree`` element) before it is
      compiled, or None;
    * ``behavior``: :class:`peda.behavior.settings.BehaviorConfig` fields where this
      environment's behaviour training departs from the defaults;
    * ``behavior_runs``: extra behaviour-training runs, name -> settings over ``behavior``
      (``docs/behavior.md``);
    * ``amateur_random_actions``: the amateur action rule's first branch is a uniform random
      action instead of the kept expert action (D4MORL's Swimmer, paper Appendix C);
    * ``hv_scale``, ``sparsity_scale``: the row scales the tables print the metric with;
    * ``paper_hypervolume``: quality -> the paper's row of :data:`PAPER_COLUMNS`, in units of
      ``hv_scale`` (empty for an environment outside the paper);
    * ``behavior_target``: the share of the paper's expert B the behaviour ensemble aims at
      (``peda behavior-report``), or None.
    """
    if not isinstance(task, Task):
        raise TypeError(f"register_env needs a peda.envs.tasks.Task, got {type(task).__name__}")
    where = f"register_env({task.env_id!r})"
    if len(task.objective_names) != task.n_obj:
        raise ValueError(f"{where}: {task.n_obj} objectives but {len(task.objective_names)} "
                         f"objective_names")
    if task.reset_qvel not in ("uniform", "normal"):
        raise ValueError(f"{where}: reset_qvel must be 'uniform' or 'normal', got "
                         f"{task.reset_qvel!r}")
    if not label:
        raise ValueError(f"{where}: label must be a non-empty string")
    if task.env_id in ENVS:
        raise ValueError(f"environment {task.env_id!r} is registered twice "
                         f"({ENVS[task.env_id].module} and {_caller_module()})")
    for quality, row in (paper_hypervolume or {}).items():
        if len(row) != len(PAPER_COLUMNS):
            raise ValueError(f"{task.env_id}: paper_hypervolume[{quality!r}] needs "
                             f"{len(PAPER_COLUMNS)} values ({', '.join(PAPER_COLUMNS)})")
    spec = EnvSpec(task, label, asset, edit_model, _frozen(behavior),
                   _frozen({k: _frozen(v) for k, v in (behavior_runs or {}).items()}),
                   bool(amateur_random_actions), float(hv_scale), float(sparsity_scale),
                   _frozen({q: tuple(r) for q, r in (paper_hypervolume or {}).items()}),
                   behavior_target, _caller_module())
    ENVS[task.env_id] = spec
    return spec


def _caller_module() -> str:
    frame = sys._getframe(2)
    return frame.f_globals.get("__name__", "?")


def _modules_to_import() -> list[str]:
    import pkgutil

    pkg = importlib.import_module(BUILTIN_PACKAGE)
    names = [f"{BUILTIN_PACKAGE}.{info.name}"
             for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda i: i.name)
             if not info.name.startswith("_")]
    from importlib.metadata import entry_points

    names += [ep.value for ep in sorted(entry_points(group=ENTRY_POINT_GROUP),
                                        key=lambda ep: ep.name)]
    names += [m.strip() for m in os.environ.get(MODULES_VAR, "").split(",") if m.strip()]
    return list(dict.fromkeys(names))


def discover(refresh: bool = False) -> dict[str, EnvSpec]:
    """Import every environment module (see the module docstring) so its
    :func:`register_env` call runs.

    A module that fails to import is skipped with one warning line on stderr naming it and
    recorded in :data:`BROKEN`; the other environments stay usable.
    """
    global _discovered
    if _discovered and not refresh:
        return ENVS
    _discovered = True
    BROKEN.clear()
    for module in _modules_to_import():
        if module in sys.modules:
            continue
        try:
            importlib.import_module(module)
        except Exception as e:  # noqa: BLE001 - any import failure is reported, not raised
            reason = f"{module}: {type(e).__name__}: {e}".splitlines()[0]
            print(f"peda: warning: environment module skipped: {reason}", file=sys.stderr)
            BROKEN[module] = reason
    return ENVS


def env_ids() -> tuple[str, ...]:
    """The registered environment ids, in registration (table) order."""
    return tuple(discover())


class UnknownEnvError(KeyError):
    """An environment id that is not registered."""

    def __str__(self) -> str:  # KeyError quotes its message; we want a readable line
        return self.args[0]


def unknown_env_error(env_id: str) -> UnknownEnvError:
    broken = "".join(f"; not importable: {r}" for r in BROKEN.values())
    return UnknownEnvError(f"unknown environment {env_id!r}; known environments: "
                           f"{', '.join(discover())}{broken}")


def get_spec(env_id: str) -> EnvSpec:
    """The registration of ``env_id``, or a clear error naming the bad id."""
    try:
        return discover()[env_id]
    except KeyError:
        raise unknown_env_error(env_id) from None


def get_task(env_id: str) -> Task:
    """The :class:`~peda.envs.tasks.Task` of ``env_id``, or a clear error naming the bad id."""
    return get_spec(env_id).task
