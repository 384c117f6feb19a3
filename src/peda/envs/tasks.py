"""Observations, objectives and termination of the six D4MORL environments.

Every function here works on a *batch* of states (arrays with a leading batch axis) so the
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

from peda.vocab import ENV_IDS, MAX_EPISODE_STEPS  # noqa: F401  (declared once there)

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


def _all_finite(qpos: Array, qvel: Array) -> Array:
    return np.isfinite(qpos).all(axis=1) & np.isfinite(qvel).all(axis=1)


# --- Ant -------------------------------------------------------------------------------
def _ant_obs(qpos, qvel):
    return np.concatenate([qpos[:, 2:], qvel], axis=1)


def _ant_obj(xpos0, xpos1, action, dt):
    # xpos of the torso as MuJoCo leaves it after mj_step (Task.velocity_body), not qpos[0:2]:
    # this is what PGMORL's Ant read, and so what the paper's data hold.
    alive_minus_ctrl = 1.0 - 0.5 * np.sum(action**2, axis=1)
    vx = (xpos1[:, 0] - xpos0[:, 0]) / dt
    vy = (xpos1[:, 1] - xpos0[:, 1]) / dt
    return np.stack([vx + alive_minus_ctrl, vy + alive_minus_ctrl], axis=1)


def _ant_done(qpos, qvel):
    # PGMORL's Ant has no height check: only a non-finite state ends the episode.
    return ~_all_finite(qpos, qvel)


# --- HalfCheetah -----------------------------------------------------------------------
def _cheetah_obs(qpos, qvel):
    return np.concatenate([qpos[:, 1:], qvel], axis=1)


def _cheetah_obj(qpos0, qpos1, action, dt):
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    speed = np.minimum(4.0, vx) + 1.0
    energy = 4.0 - np.sum(action**2, axis=1) + 1.0
    return np.stack([speed, energy], axis=1)


def _cheetah_done(qpos, qvel):
    flipped = np.abs(qpos[:, 2]) >= np.deg2rad(50.0)
    return flipped | ~_all_finite(qpos, qvel)


# --- Hopper (2 and 3 objectives) -------------------------------------------------------
def _hopper_obs(qpos, qvel):
    return np.concatenate([qpos[:, 1:], np.clip(qvel, -10.0, 10.0)], axis=1)


def _hopper_obj2(qpos0, qpos1, action, dt):
    # The jump objective is 12 * (z - 1.25), NOT divided by dt as the paper's appendix
    # formula reads: PGMORL's code (which produced the paper's numbers) does this.
    o = 1.0 - 2e-4 * np.sum(action**2, axis=1)
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    jump = 12.0 * (qpos1[:, 1] - 1.25)
    return np.stack([1.5 * vx + o, jump + o], axis=1)


def _hopper_obj3(qpos0, qpos1, action, dt):
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    jump = 12.0 * (qpos1[:, 1] - 1.25)
    energy = 4.0 - np.sum(action**2, axis=1)
    return np.stack([1.5 * vx + 1.0, jump + 1.0, energy + 1.0], axis=1)


def _hopper_done(qpos, qvel):
    healthy = (qpos[:, 1] > 0.4) & (np.abs(qpos[:, 2:6]) < np.pi / 2).all(axis=1)
    return ~healthy | ~_all_finite(qpos, qvel)


# --- Swimmer ---------------------------------------------------------------------------
def _swimmer_obs(qpos, qvel):
    return np.concatenate([qpos[:, 2:], qvel], axis=1)


def _swimmer_obj(qpos0, qpos1, action, dt):
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    energy = 0.3 - 0.15 * np.sum(action**2, axis=1)
    return np.stack([vx, energy], axis=1)


def _swimmer_done(qpos, qvel):
    # Never terminates (a non-finite state aside, which would poison the data).
    return ~_all_finite(qpos, qvel)


# --- Walker2d --------------------------------------------------------------------------
def _walker_obs(qpos, qvel):
    return np.concatenate([qpos[:, 1:], np.clip(qvel, -10.0, 10.0)], axis=1)


def _walker_obj(qpos0, qpos1, action, dt):
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    energy = 4.0 - np.sum(action**2, axis=1) + 1.0
    return np.stack([vx + 1.0, energy], axis=1)


def _walker_done(qpos, qvel):
    z, angle = qpos[:, 1], qpos[:, 2]
    healthy = (z > 0.8) & (z < 2.0) & (angle > -1.0) & (angle < 1.0)
    return ~healthy | ~_all_finite(qpos, qvel)


TASKS: dict[str, Task] = {
    t.env_id: t
    for t in (
        Task("MO-Ant-v2", 5, 27, 2, ("x_velocity", "y_velocity"), _ant_obs, _ant_obj, _ant_done,
             reset_qvel="normal", velocity_body="torso"),
        Task("MO-HalfCheetah-v2", 5, 17, 2, ("speed", "energy"), _cheetah_obs, _cheetah_obj,
             _cheetah_done, reset_qvel="normal"),
        Task("MO-Hopper-v2", 5, 11, 2, ("speed", "jump"), _hopper_obs, _hopper_obj2, _hopper_done,
             keep_height=True),
        Task("MO-Hopper-v3", 5, 11, 3, ("speed", "jump", "energy"), _hopper_obs, _hopper_obj3,
             _hopper_done, keep_height=True),
        Task("MO-Swimmer-v2", 4, 8, 2, ("speed", "energy"), _swimmer_obs, _swimmer_obj,
             _swimmer_done),
        Task("MO-Walker2d-v2", 4, 17, 2, ("speed", "energy"), _walker_obs, _walker_obj,
             _walker_done),
    )
}

if tuple(TASKS) != ENV_IDS:  # the tasks must be exactly the vocabulary's environments
    raise ImportError(f"peda.envs.tasks defines {tuple(TASKS)}, peda.vocab.ENV_IDS is {ENV_IDS}")


class UnknownEnvError(KeyError):
    """An environment id that is not one of the six D4MORL environments."""

    def __str__(self) -> str:  # KeyError quotes its message; we want a readable line
        return self.args[0]


def unknown_env_error(env_id: str) -> UnknownEnvError:
    return UnknownEnvError(
        f"unknown environment {env_id!r}; known D4MORL environments: {', '.join(ENV_IDS)}"
    )


def get_task(env_id: str) -> Task:
    """The :class:`Task` of ``env_id``, or a clear error naming the bad id."""
    try:
        return TASKS[env_id]
    except KeyError:
        raise unknown_env_error(env_id) from None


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
