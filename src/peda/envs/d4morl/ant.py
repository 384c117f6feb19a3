"""MO-Ant-v2: x- and y-velocity (PGMORL's Ant, ``docs/environments.md``)."""

from __future__ import annotations

import numpy as np

from peda.envs.registry import register_env
from peda.envs.tasks import Task, all_finite


def observe(qpos, qvel):
    return np.concatenate([qpos[:, 2:], qvel], axis=1)


def objectives(xpos0, xpos1, action, dt):
    # xpos of the torso as MuJoCo leaves it after mj_step (Task.velocity_body), not qpos[0:2]:
    # this is what PGMORL's Ant read, and so what the paper's data hold.
    alive_minus_ctrl = 1.0 - 0.5 * np.sum(action**2, axis=1)
    vx = (xpos1[:, 0] - xpos0[:, 0]) / dt
    vy = (xpos1[:, 1] - xpos0[:, 1]) / dt
    return np.stack([vx + alive_minus_ctrl, vy + alive_minus_ctrl], axis=1)


def terminated(qpos, qvel):
    # PGMORL's Ant has no height check: only a non-finite state ends the episode.
    return ~all_finite(qpos, qvel)


def edit_model(root) -> None:
    """PGMORL's Ant: gear 100 on every motor."""
    for motor in root.iter("motor"):
        motor.set("gear", "100")


register_env(
    Task("MO-Ant-v2", 5, 27, 2, ("x_velocity", "y_velocity"), observe, objectives, terminated,
         reset_qvel="normal", velocity_body="torso"),
    label="Ant", asset="ant.xml", edit_model=edit_model,
    hv_scale=1e6, sparsity_scale=1e4,
    paper_hypervolume={"expert": (6.32, 6.21, 6.41, 4.88, 5.76, 5.52, 5.52, 0.84, 3.52),
                       "amateur": (5.61, 5.92, 6.07, 4.37, 5.62, 4.88, 4.37, 2.34, 2.80)},
    behavior_target=0.50,
)
