"""MO-HalfCheetah-v2: speed and energy (PGMORL's HalfCheetah, ``docs/environments.md``)."""

from __future__ import annotations

import numpy as np

from peda.envs.registry import register_env
from peda.envs.tasks import Task, all_finite


def observe(qpos, qvel):
    return np.concatenate([qpos[:, 1:], qvel], axis=1)


def objectives(qpos0, qpos1, action, dt):
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    speed = np.minimum(4.0, vx) + 1.0
    energy = 4.0 - np.sum(action**2, axis=1) + 1.0
    return np.stack([speed, energy], axis=1)


def terminated(qpos, qvel):
    flipped = np.abs(qpos[:, 2]) >= np.deg2rad(50.0)
    return flipped | ~all_finite(qpos, qvel)


# Physically identical to PGMORL's model: no edit_model.
register_env(
    Task("MO-HalfCheetah-v2", 5, 17, 2, ("speed", "energy"), observe, objectives, terminated,
         reset_qvel="normal"),
    label="HalfCheetah", asset="half_cheetah.xml",
    hv_scale=1e6, sparsity_scale=1e4,
    paper_hypervolume={"expert": (5.79, 5.73, 5.78, 5.54, 5.63, 5.59, 4.19, 1.53, 3.78),
                       "amateur": (5.68, 5.69, 5.77, 5.46, 5.54, 5.51, 4.66, 2.92, 4.41)},
    behavior_target=0.75,
)
