"""The registered environments (the six D4MORL ones: ``docs/environments.md``), registered
with gymnasium on import.

>>> import peda.envs
>>> env = peda.envs.make("MO-Hopper-v2")
>>> obs, info = env.reset(seed=0)
>>> obs, reward_vector, terminated, truncated, info = env.step(env.action_space.sample())

``make`` returns the environment wrapped in gymnasium's 500-step ``TimeLimit``;
:class:`BatchedEnv` steps many copies at once for collection and evaluation. One module per
environment declares it (:mod:`peda.envs.registry`, ``docs/tutorials/add-environment.md``).

This package imports only gymnasium and the registry (``peda.vocab`` reads the ids from it);
the MuJoCo side (:class:`BatchedEnv`, the models) loads on first use.
"""

from __future__ import annotations

import re
import warnings

import gymnasium

from peda.envs.registry import (ENVS, MAX_EPISODE_STEPS, UnknownEnvError, env_ids, get_spec,
                                get_task)
from peda.envs.tasks import Task

__all__ = ["ENV_IDS", "MAX_EPISODE_STEPS", "TASKS", "Task", "BatchedEnv", "UnknownEnvError",
           "get_spec", "get_task", "make", "register_all"]


def register_all() -> None:
    """Register every environment's id with gymnasium (idempotent), so that
    ``gymnasium.make(ID)`` works once this package is imported, and ``gymnasium.make(
    "peda.envs:ID")`` (gymnasium imports the module before the id) works without importing it.

    The ids are D4MORL's (its datasets and ours are named by them). D4MORL's
    3-objective Hopper is ``MO-Hopper-v3``, which gymnasium's version scheme reads as a newer
    ``MO-Hopper-v2`` and so warns "out of date" on every make of the 2-objective one; that
    one warning is silenced for any registered id that another registered id outranks this
    way (they are different tasks, not versions).
    """
    from gymnasium.envs.registration import parse_env_id

    ids = env_ids()
    for env_id in ids:
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="peda.envs.mo_env:MOMujocoEnv",
                               max_episode_steps=MAX_EPISODE_STEPS,
                               kwargs={"env_id": env_id}, disable_env_checker=True)
    parsed = [parse_env_id(e) for e in ids]
    for env_id, (ns, name, version) in zip(ids, parsed):
        if version is not None and any(n == ns and m == name and v is not None and v > version
                                       for n, m, v in parsed):
            warnings.filterwarnings("ignore", message=rf".*The environment {re.escape(env_id)} "
                                    r"is out of date", category=DeprecationWarning)


def make(env_id: str, **kwargs) -> gymnasium.Env:
    """Make one environment (with the 500-step time limit): ``gymnasium.make(env_id)``
    after a clear error for an id that is not registered.

    Keyword arguments go to :class:`peda.envs.mo_env.MOMujocoEnv` (``reset_noise_scale``,
    ``render_mode``) or to ``gymnasium.make`` (``max_episode_steps``).
    """
    get_task(env_id)  # a clear error for an unknown id, before gymnasium's own
    register_all()
    return gymnasium.make(env_id, **kwargs)


def __getattr__(name):
    # The MuJoCo-backed stepper loads on first use, not on ``import peda.envs``.
    if name == "BatchedEnv":
        from peda.envs.batched import BatchedEnv

        return BatchedEnv
    raise AttributeError(f"module 'peda.envs' has no attribute {name!r}")


register_all()
#: The registered ids and their tasks, in registration (table) order.
ENV_IDS: tuple[str, ...] = env_ids()
TASKS = {env_id: spec.task for env_id, spec in ENVS.items()}
