"""The six D4MORL environments (PGMORL's, paper Appendix A), registered with gymnasium.

>>> import peda.envs
>>> env = peda.envs.make("MO-Hopper-v2")
>>> obs, info = env.reset(seed=0)
>>> obs, reward_vector, terminated, truncated, info = env.step(env.action_space.sample())

``make`` returns the environment wrapped in gymnasium's 500-step ``TimeLimit``;
:class:`BatchedEnv` steps many copies at once for collection and evaluation.
"""

from __future__ import annotations

import warnings

import gymnasium

from peda.envs.batched import BatchedEnv
from peda.envs.tasks import ENV_IDS, MAX_EPISODE_STEPS, TASKS, Task, UnknownEnvError, get_task

__all__ = ["ENV_IDS", "MAX_EPISODE_STEPS", "TASKS", "Task", "BatchedEnv", "UnknownEnvError",
           "get_task", "make", "register_all"]


def register_all() -> None:
    """Register the six ids with gymnasium (idempotent)."""
    for env_id in ENV_IDS:
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="peda.envs.mo_env:MOMujocoEnv",
                               max_episode_steps=MAX_EPISODE_STEPS,
                               kwargs={"env_id": env_id}, disable_env_checker=True)


def make(env_id: str, **kwargs) -> gymnasium.Env:
    """Make one D4MORL environment (with the 500-step time limit).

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


register_all()
