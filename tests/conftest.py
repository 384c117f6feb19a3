"""Shared fixtures: small, fast stand-ins for the shipped artifacts."""

from __future__ import annotations

import os

import numpy as np
import pytest

# Tests run on 2 shared cores: keep torch to one thread unless a test says otherwise.
os.environ.setdefault("OMP_NUM_THREADS", "1")


def make_tiny_ensemble(env_id: str, n_policies: int = 4, seed: int = 0, evaluate: bool = True,
                       episodes: int = 2):
    """A random-weight behaviour ensemble for ``env_id`` (64-64 tanh, like the real ones).

    With ``evaluate`` the recorded ``G`` is measured by rolling the policies out, so the
    closest-policy rule and the achievable region behave like a real ensemble's.
    """
    from peda.behavior.train import ensemble_from_arrays, evaluate_policies
    from peda.envs import get_task
    from peda.envs.models import build_model

    task = get_task(env_id)
    nu = build_model(env_id).nu
    rng = np.random.default_rng(seed)
    items = []
    for _ in range(n_policies):
        sizes = [task.obs_dim, 64, 64, nu]
        it = {}
        for k in range(3):
            it[f"layer{k}.weight"] = (rng.normal(size=(sizes[k + 1], sizes[k])) /
                                      np.sqrt(sizes[k])).astype(np.float32)
            it[f"layer{k}.bias"] = (0.1 * rng.normal(size=sizes[k + 1])).astype(np.float32)
        it["obs_mean"] = rng.normal(size=task.obs_dim) * 0.1
        it["obs_var"] = np.ones(task.obs_dim)
        items.append(it)
    records = [{"id": i, "weight": None, "train_steps": 0} for i in range(n_policies)]
    ens = ensemble_from_arrays(env_id, items, records=records, meta={"tiny": True})
    if evaluate:
        G, G_std = evaluate_policies(ens, episodes=episodes)
        ens = ensemble_from_arrays(env_id, items, G, G_std, records, {"tiny": True})
        for r, g, s in zip(records, G, G_std):
            r["G"], r["G_std"] = g.tolist(), s.tolist()
    return ens


@pytest.fixture
def tiny_behavior_root(tmp_path):
    """A function ``root(env_id, ...) -> Path`` writing a tiny ensemble under tmp_path.

    The returned directory is laid out like ``data/behavior``: ``root / env_id``.
    """
    root = tmp_path / "behavior"

    def _make(env_id: str = "MO-Hopper-v2", n_policies: int = 4, seed: int = 0):
        make_tiny_ensemble(env_id, n_policies, seed).save(root / env_id)
        return root

    return _make


def rerun_a_second_later_gives_the_same_bytes(argv: list[str], out) -> bytes:
    """Run ``peda ARGV`` twice, a second apart, deleting ``out`` in between; assert both
    runs exit 0 and write the same bytes to ``out`` (no time or host in the file)."""
    import time

    from peda.cli import main

    assert main(argv) == 0
    first = out.read_bytes()
    out.unlink()
    time.sleep(1.1)  # a timestamp with one-second resolution would now differ
    assert main(argv) == 0
    assert out.read_bytes() == first
    return first
