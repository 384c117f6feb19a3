"""A trained policy in your own code: :func:`load_policy` reads a policy artifact
(docs/methods.md, "Policy artifact"), :func:`rollout` runs it in its environment for a
preference and returns the return vectors, with the initial return targets from the
policy's own RTG regressor, as the evaluation gives them (docs/evaluation.md, "Protocol").

Example (``tests/test_policy_api.py`` runs it on a tiny trained policy)::

    >>> import peda
    >>> policy = peda.load_policy("results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0")
    >>> returns = peda.rollout(policy, [0.3, 0.7], episodes=2, seed=0)
    >>> returns.shape      # one return vector (speed, energy) per episode
    (2, 2)
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np


def load_policy(path: str | os.PathLike, device: str = "cpu"):
    """The policy of the artifact directory ``path`` (or its ``policy.json``), on ``device``
    (``"auto"``: CUDA when present). The weights' sha256 is checked against ``policy.json``;
    a file that is not an artifact is a one-line ``ValueError``."""
    from peda.methods import load_policy as _load

    policy = _load(path, device=device)
    path = Path(path)
    # Where the artifact was read from: a regressor it names by a relative path is there.
    policy.path = path if path.is_dir() else path.parent
    return policy


def rollout(policy, preference, episodes: int = 1, seed: int = 0, *, targets=None,
            env_id: str | None = None, max_episode_steps: int | None = None) -> np.ndarray:
    """Roll ``policy`` (from :func:`load_policy`, or an artifact path) out ``episodes``
    times for ``preference`` (``n_obj`` weights on the simplex) and return the raw return
    vectors, shape ``(episodes, n_obj)``; a ``(P, n_obj)`` array of preferences gives
    ``(P, episodes, n_obj)``, all rolled out together.

    Episode ``e`` starts from the evaluation's reset seed :func:`peda.evaluate.reset_seeds`
    ``(seed)[e]``, so the same call gives the same returns. ``targets`` (the initial return
    targets, raw units, the shape of the preferences) default to the policy's RTG
    regressor's prediction for each preference. ``env_id`` defaults to the policy's
    environment (another one is refused); episodes end at the environment's horizon.
    """
    from peda.evaluate import EvaluationError, evaluate_policy, policy_targets

    if isinstance(policy, (str, os.PathLike)):
        policy = load_policy(policy)
    if not isinstance(episodes, (int, np.integer)) or isinstance(episodes, bool) or episodes < 1:
        raise EvaluationError(f"episodes must be a positive integer, got {episodes!r}")
    prefs = np.asarray(preference, dtype=np.float64)
    single = prefs.ndim == 1
    P = prefs[None] if single else prefs
    n_obj = int(policy.n_obj)
    if P.ndim != 2 or P.shape[1] != n_obj:
        raise EvaluationError(f"preference must have {n_obj} weights (the policy's objectives) "
                              f"or be a (P, {n_obj}) array, got shape {prefs.shape}")
    if not np.isfinite(P).all() or (P < 0).any() or not np.allclose(P.sum(axis=1), 1.0):
        raise EvaluationError("preference weights must be non-negative and sum to 1")
    if targets is None:
        meta = getattr(policy, "meta", {})
        T, _ = policy_targets(policy, Path(getattr(policy, "path", ".")), meta, P)
    else:
        T = np.asarray(targets, dtype=np.float64)
        T = T[None] if single and T.ndim == 1 else T
    res = evaluate_policy(policy, env_id or policy.env_id, P, T, int(episodes), seed,
                          progress=False, max_episode_steps=max_episode_steps)
    return res.returns[0] if single else res.returns
