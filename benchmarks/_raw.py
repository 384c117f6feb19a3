"""Shared by the speed benchmarks: the raw ``mj_step`` reference and random ensembles."""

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


#: Ensemble sizes of the paper's PGMORL behaviour policies (docs/behavior.md).
PAPER_ENSEMBLE = {"MO-Ant-v2": 70, "MO-HalfCheetah-v2": 234, "MO-Hopper-v2": 96,
                  "MO-Swimmer-v2": 174, "MO-Walker2d-v2": 365, "MO-Hopper-v3": 2445}


def random_ensemble(env_id: str, n_policies: int, seed: int = 0):
    """Random 64-64 tanh policies with return vectors spread over the simplex (so the
    closest-policy rule uses every policy): the cost of a real ensemble, no training."""
    from peda.behavior.ensemble import Ensemble

    task = get_task(env_id)
    model = build_model(env_id)
    rng = np.random.default_rng(seed)
    sizes = [task.obs_dim, 64, 64, model.nu]
    layers = []
    for k in range(3):
        w = rng.normal(size=(n_policies, sizes[k + 1], sizes[k])) / np.sqrt(sizes[k])
        b = 0.1 * rng.normal(size=(n_policies, sizes[k + 1]))
        layers.append((w.astype(np.float32), b.astype(np.float32)))
    G = 1000.0 * rng.dirichlet(np.ones(task.n_obj), size=n_policies)
    return Ensemble(env_id, layers, rng.normal(size=(n_policies, task.obs_dim)) * 0.1,
                    np.ones((n_policies, task.obs_dim)), G, np.zeros_like(G),
                    records=[{"id": i} for i in range(n_policies)], meta={"benchmark": True},
                    action_low=model.actuator_ctrlrange[:, 0].copy(),
                    action_high=model.actuator_ctrlrange[:, 1].copy())
