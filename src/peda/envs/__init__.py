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

import warnings

import gymnasium

from peda.envs.registry import (ENVS, MAX_EPISODE_STEPS, UnknownEnvError, env_ids, get_spec,
                                get_task)
from peda.envs.tasks import Task

__all__ = ["ENV_IDS", "MAX_EPISODE_STEPS", "TASKS", "Task", "BatchedEnv", "UnknownEnvError",
           "get_spec", "get_task", "make", "register_all"]


def register_all() -> None:
    """Register every environment's id with gymnasium (idempotent)."""
    for env_id in env_ids():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="peda.envs.mo_env:MOMujocoEnv",
                               max_episode_steps=MAX_EPISODE_STEPS,
                               kwargs={"env_id": env_id}, disable_env_checker=True)


def make(env_id: str, **kwargs) -> gymnasium.Env:
    """Make one environment (with the 500-step time limit).

    Keyword arguments go to :class:`peda.envs.mo_env.MOMujocoEnv` (``reset_noise_scale``,
    ``render_mode``) or to ``gymnasium.make`` (``max_episode_steps``).
    """
    get_task(env_id)  # a clear error for an unknown id, before gymnasium's own
    register_all()
    with warnings.catch_warnings():
        # gymnasium warns that "MO-Hopper-v2 is out of date" because MO-Hopper-v3 exists;
        # here v3 is a different task (3 objectives), not a newer version.
        warnings.filterwarnings("ignore", message=".*out of date.*")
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
