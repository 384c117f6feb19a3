"""What turns MuJoCo state into an MO-RL environment: the :class:`Task` that each
environment module declares (``peda.envs.d4morl``, :func:`peda.envs.registry.register_env`),
the reset noise, and the positions the objectives difference.

Every function of a task works on a *batch* of states (arrays with a leading batch axis) so the
single gymnasium environment and the batched stepper share one implementation: a reward
computed for a batch of 1 is by construction the reward computed for a batch of 512.

Facts from PGMORL's code, which decided the paper's numbers (``docs/environments.md``):
velocities are finite differences over one env step, ``(x_after - x_before) / dt``; the action
cost uses the clipped action; episodes are cut at 500 steps.

The positions ``x`` are what the original read: the root joint's ``qpos`` for five
environments, and for Ant the torso body's world position ``data.xpos`` read after
``mj_step`` (:attr:`Task.velocity_body`). MuJoCo computes ``xpos`` during the step's
position stage, before the final integration, so after ``mj_step`` it describes the state
one integration substep earlier than ``qpos`` (with RK4 the last Runge-Kutta stage's
state): Ant's per-step objectives differ from those of ``qpos`` differences by up to 0.06
over 120 random steps (docs/methods.md, "Where we differ from the authors' code").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

#: Reset-noise scale of the paper's data-collection convention.
RESET_NOISE = 1e-3

Array = np.ndarray


@dataclass(frozen=True)
class Task:
    """What turns MuJoCo state into an MO-RL environment.

    ``objectives(pos_before, pos_after, action, dt)`` returns ``(B, n_obj)``, where ``pos`` is
    ``qpos``, or with ``velocity_body`` set the world position ``xpos`` of that body as MuJoCo
    leaves it after ``mj_step`` (read before and after the env step; see the module docstring);
    ``observe(qpos, qvel)`` returns ``(B, obs_dim)``; ``terminated(qpos, qvel)`` returns
    ``(B,)`` booleans. ``reset_qvel`` is ``"uniform"`` (qvel += U(-c, c)) or ``"normal"``
    (qvel += c N(0, 1)); ``keep_height`` pins qpos[1] to its initial value (Hopper).
    """

    env_id: str
    frame_skip: int
    obs_dim: int
    n_obj: int
    objective_names: tuple[str, ...]
    observe: Callable[[Array, Array], Array]
    objectives: Callable[[Array, Array, Array, float], Array]
    terminated: Callable[[Array, Array], Array]
    reset_qvel: str = "uniform"
    keep_height: bool = False
    #: Body whose ``data.xpos`` gives the velocities (Ant: "torso"); None: the root ``qpos``.
    velocity_body: str | None = None
    #: Per-episode bounds of the objectives, documentation for ``reward_space`` only.
    reward_low: float = -np.inf
    reward_high: float = np.inf


def all_finite(qpos: Array, qvel: Array) -> Array:
    """Per row: is the whole state finite? (every task ends an episode on a non-finite one)"""
    return np.isfinite(qpos).all(axis=1) & np.isfinite(qvel).all(axis=1)


def reset_noise(task: Task, init_qpos: Array, init_qvel: Array, rng: np.random.Generator,
                scale: float = RESET_NOISE) -> tuple[Array, Array]:
    """One initial state with the paper's reset noise (``docs/environments.md``).

    The draw order (qpos first, then qvel) is part of the contract: the single and the
    batched environments call this with the same per-episode generator and so start from
    bit-identical states.
    """
    qpos = init_qpos + rng.uniform(-scale, scale, size=init_qpos.shape)
    if task.keep_height:
        qpos[1] = init_qpos[1]
    if task.reset_qvel == "normal":
        qvel = init_qvel + scale * rng.standard_normal(size=init_qvel.shape)
    else:
        qvel = init_qvel + rng.uniform(-scale, scale, size=init_qvel.shape)
    return qpos, qvel


class PositionReader:
    """Reads the positions a :class:`Task`'s objectives take from an ``MjData``.

    Built once per model (the body id is looked up once); call it on a data right after
    ``mj_forward`` (reset) or ``mj_step`` and keep the copy it returns for the next step.
    """

    def __init__(self, task: Task, model) -> None:
        import mujoco

        self._body = None
        if task.velocity_body is not None:
            self._body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, task.velocity_body)
            if self._body < 0:
                raise ValueError(f"{task.env_id}: model has no body {task.velocity_body!r}")

    def __call__(self, data) -> Array:
        if self._body is None:
            return data.qpos.copy()
        return data.xpos[self._body].copy()
