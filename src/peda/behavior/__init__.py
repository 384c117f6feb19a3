"""Behaviour policies: PGMORL-style PPO ensembles (docs/behavior.md).

Collection needs only :func:`load_ensemble` and the :class:`Ensemble` it returns
(``select(prefs)``, batched ``act(obs, policy_ids)``); training (``peda.behavior.train``)
is the only part that imports stable-baselines3.
"""

from peda.behavior.ensemble import Ensemble, EnsembleError, load_ensemble

__all__ = ["Ensemble", "EnsembleError", "load_ensemble"]
