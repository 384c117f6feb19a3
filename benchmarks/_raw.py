"""The reference every speed benchmark compares with: bare ``mj_step`` on one core."""

from __future__ import annotations

import time

import mujoco
import numpy as np

from peda.envs import get_task
from peda.envs.models import build_model


def raw_rate(env_id: str, seconds: float, clock=time.perf_counter) -> float:
    """Env steps/s of ``mj_step(nstep=frame_skip)`` on one MjData with random controls.

    No Python environment around it; a fresh start every 1000 steps, like short episodes.
    ``clock`` is ``time.perf_counter`` (wall) or ``time.process_time`` (CPU, for a loaded
    machine).
    """
    m = build_model(env_id)
    d = mujoco.MjData(m)
    fs = get_task(env_id).frame_skip
    rng = np.random.default_rng(0)
    actions = rng.uniform(m.actuator_ctrlrange[:, 0], m.actuator_ctrlrange[:, 1], size=(1000, m.nu))
    steps, t0 = 0, clock()
    while clock() - t0 < seconds:
        for a in actions:
            d.ctrl[:] = a
            mujoco.mj_step(m, d, nstep=fs)
        steps += len(actions)
        mujoco.mj_resetData(m, d)
    return steps / (clock() - t0)
