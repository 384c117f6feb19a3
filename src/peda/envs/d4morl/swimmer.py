"""MO-Swimmer-v2: speed and energy (PGMORL's Swimmer, ``docs/environments.md``)."""

from __future__ import annotations

import numpy as np

from peda.envs.registry import register_env
from peda.envs.tasks import Task, all_finite


def observe(qpos, qvel):
    return np.concatenate([qpos[:, 2:], qvel], axis=1)


def objectives(qpos0, qpos1, action, dt):
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    energy = 0.3 - 0.15 * np.sum(action**2, axis=1)
    return np.stack([vx, energy], axis=1)


def terminated(qpos, qvel):
    # Never terminates (a non-finite state aside, which would poison the data).
    return ~all_finite(qpos, qvel)


def edit_model(root) -> None:
    """PGMORL's Swimmer: gear 300, and nothing collides (its XML declared
    collision="predefined" with no pairs)."""
    for motor in root.iter("motor"):
        motor.set("gear", "300")
    for geom in root.iter("geom"):
        geom.set("contype", "0")
        geom.set("conaffinity", "0")


register_env(
    Task("MO-Swimmer-v2", 4, 8, 2, ("speed", "energy"), observe, objectives, terminated),
    label="Swimmer", asset="swimmer.xml", edit_model=edit_model,
    behavior={
        # The forward objective needs a long horizon: 0.995 does not learn to swim.
        "gamma": 0.9999,
        # Started from the middle every weight collapses to standing still (an easy optimum
        # of the energy term); from the speed end the others inherit a swimming gait.
        "start_weight": [1.0, 0.0],
        # RL Zoo's Swimmer rollout (1 env x 2048 steps, minibatch 64, raw rewards): speed
        # is the front's bottleneck, and this setting swims fastest (docs/behavior.md).
        "n_envs": 1, "n_steps": 2048, "batch_size": 64, "norm_reward": False,
    },
    amateur_random_actions=True,
    hv_scale=1e4, sparsity_scale=1.0,
    paper_hypervolume={"expert": (3.25, 3.15, 3.24, 3.21, 3.22, 2.49, 3.19, 1.68, 2.08),
                       "amateur": (2.11, 1.67, 2.79, 2.82, 1.69, 0.96, 2.93, 0.46, 0.74)},
    behavior_target=0.50,
)
