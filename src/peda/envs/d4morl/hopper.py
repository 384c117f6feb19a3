"""MO-Hopper-v2 (speed, jump) and MO-Hopper-v3 (speed, jump, energy): PGMORL's Hopper
(``docs/environments.md``). Both share the body, the observation and the termination; v3
is a different task (the energy term split out as a third objective), not a newer version.
"""

from __future__ import annotations

import numpy as np

from peda.envs.registry import register_env
from peda.envs.tasks import Task, all_finite


def observe(qpos, qvel):
    return np.concatenate([qpos[:, 1:], np.clip(qvel, -10.0, 10.0)], axis=1)


def objectives2(qpos0, qpos1, action, dt):
    # The jump objective is 12 * (z - 1.25), NOT divided by dt as the paper's appendix
    # formula reads: PGMORL's code (which produced the paper's numbers) does this.
    o = 1.0 - 2e-4 * np.sum(action**2, axis=1)
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    jump = 12.0 * (qpos1[:, 1] - 1.25)
    return np.stack([1.5 * vx + o, jump + o], axis=1)


def objectives3(qpos0, qpos1, action, dt):
    vx = (qpos1[:, 0] - qpos0[:, 0]) / dt
    jump = 12.0 * (qpos1[:, 1] - 1.25)
    energy = 4.0 - np.sum(action**2, axis=1)
    return np.stack([1.5 * vx + 1.0, jump + 1.0, energy + 1.0], axis=1)


def terminated(qpos, qvel):
    healthy = (qpos[:, 1] > 0.4) & (np.abs(qpos[:, 2:6]) < np.pi / 2).all(axis=1)
    return ~healthy | ~all_finite(qpos, qvel)


def edit_model(root) -> None:
    """PGMORL's Hopper: damping 40 on the three leg hinges, no joint limits, wider control
    ranges and a stronger foot motor, RK4 at a 0.002 s timestep."""
    for name in ("thigh_joint", "leg_joint", "foot_joint"):
        joint = root.find(f".//joint[@name='{name}']")
        joint.set("damping", "40")
        joint.set("limited", "false")
        joint.attrib.pop("range", None)
    ranges = {"thigh_joint": ("-2 2", "200"), "leg_joint": ("-2 2", "200"), "foot_joint": ("-4 4", "300")}
    for motor in root.iter("motor"):
        if motor.get("joint") in ranges:
            ctrlrange, gear = ranges[motor.get("joint")]
            motor.set("ctrlrange", ctrlrange)
            motor.set("gear", gear)
    root.find("option").set("integrator", "RK4")
    root.find("option").set("timestep", "0.002")


register_env(
    Task("MO-Hopper-v2", 5, 11, 2, ("speed", "jump"), observe, objectives2, terminated,
         keep_height=True),
    label="Hopper", asset="hopper.xml", edit_model=edit_model,
    hv_scale=1e7, sparsity_scale=1e5,
    paper_hypervolume={"expert": (2.09, 2.00, 2.02, 1.23, 0.33, 1.68, 1.73, 0.28, 0.02),
                       "amateur": (1.97, 1.81, 1.76, 1.35, 1.64, 1.54, 1.57, 0.01, 0.00)},
    behavior_target=0.75,
)

register_env(
    Task("MO-Hopper-v3", 5, 11, 3, ("speed", "jump", "energy"), observe, objectives3,
         terminated, keep_height=True),
    label="Hopper-3obj", asset="hopper.xml", edit_model=edit_model,
    # From scratch every policy falls early (docs/behavior.md): each weight starts from
    # the trained MO-Hopper-v2 policy that scores best on its 3-objective scalarisation.
    behavior={"init_from": "MO-Hopper-v2"},
    hv_scale=1e10, sparsity_scale=1e5,
    paper_hypervolume={"expert": (3.73, 3.38, 3.42, 2.29, 0.78, 1.05, 2.53, 0.06, 0.00),
                       "amateur": (3.09, 1.04, 2.77, 2.42, 0.59, 1.64, 1.30, 0.03, 0.10)},
    behavior_target=0.50,
)
