"""MO-Walker2d-v2: speed and energy (PGMORL's Walker2d, ``docs/environments.md``)."""

from __future__ import annotations

import numpy as np

from peda.envs.registry import register_env
from peda.envs.tasks import Task, all_finite


def observe(qpos, qvel):
    return np.concatenate([qpos[:, 1:], np.clip(qvel, -10.0, 10.0)], axis=1)


def objectives(qpos0, qpos1, action, dt):
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    energy = 4.0 - np.sum(action**2, axis=1) + 1.0
    return np.stack([vx + 1.0, energy], axis=1)


def terminated(qpos, qvel):
    z, angle = qpos[:, 1], qpos[:, 2]
    healthy = (z > 0.8) & (z < 2.0) & (angle > -1.0) & (angle < 1.0)
    return ~healthy | ~all_finite(qpos, qvel)


def edit_model(root) -> None:
    """PGMORL's Walker2d: default joint damping 3.0 and default geom density 1500. Joints
    that set their own damping (the three root joints, damping 0) keep it, as in PGMORL's
    XML."""
    default = root.find("default")
    default.find("joint").set("damping", "3.0")
    default.find("geom").set("density", "1500")


register_env(
    # walker2d.xml, NOT gymnasium's walker2d_v5.xml.
    Task("MO-Walker2d-v2", 4, 17, 2, ("speed", "energy"), observe, objectives, terminated),
    label="Walker2d", asset="walker2d.xml", edit_model=edit_model,
    # Started from the middle every weight collapses to standing still: start at the speed end.
    behavior={"start_weight": [1.0, 0.0]},
    behavior_runs={
        # The grid run plateaus at the speed end, where the front's missing area is; from
        # scratch with less action noise (log-std -1) that end learns a gait that keeps more
        # energy at the same speed, and keeps improving with more steps.
        "speed-end": {"weights": [[1.0, 0.0], [0.8, 0.2], [0.6, 0.4]], "log_std_init": -1.0,
                      "steps_per_weight": 4_000_000},
    },
    hv_scale=1e6, sparsity_scale=1e4,
    paper_hypervolume={"expert": (5.21, 4.89, 5.14, 3.74, 3.21, 0.65, 5.10, 0.07, 0.82),
                       "amateur": (4.99, 3.10, 4.98, 3.42, 1.78, 3.76, 4.32, 0.91, 0.76)},
    behavior_target=0.75,
)
