"""peda: D4MORL regenerated and the PEDA family of offline multi-objective RL agents.

Zhu et al., "Scaling Pareto-Efficient Decision Making via Offline Multi-Objective RL",
ICLR 2023. See README.md for the workflow and docs/ for each stage; ``peda.load_d4morl``
loads a dataset for your own code (docs/datasets.md), ``peda.load_policy`` and
``peda.rollout`` a trained policy and its return vectors for a preference
(:mod:`peda.policy_api`).
"""

from peda.version import __version__

__all__ = ["__version__", "load_d4morl", "load_policy", "rollout"]


def __getattr__(name):
    # ``peda.load_d4morl`` without importing the dataset and workflow modules on ``import peda``.
    if name == "load_d4morl":
        from peda.loader import load_d4morl

        return load_d4morl
    # ``peda.load_policy`` / ``peda.rollout`` without importing torch on ``import peda``.
    if name in ("load_policy", "rollout"):
        import peda.policy_api

        return getattr(peda.policy_api, name)
    raise AttributeError(f"module 'peda' has no attribute {name!r}")
