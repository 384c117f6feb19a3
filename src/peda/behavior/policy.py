"""The behaviour ensemble as a data-collecting policy: the action rule and the B row.

* :class:`ActionRule`: the expert / amateur action rule of the D4MORL datasets (paper
  Appendix C, ``docs/datasets.md`` "Collection");
* :func:`rowwise_act`: the selected policies' unclipped actions, row by row, so a row's
  action does not depend on how many rows share the call;
* :class:`BehaviorPolicy`: the ensemble behind the method contract (closest policy per
  preference, paper Appendix B, then the action rule), evaluated as the tables' B column
  (``docs/evaluation.md``).

The collector (``peda.collect``) and the evaluator (``peda.evaluate``) both use these, so
the B row acts exactly as the data was collected.
"""

from __future__ import annotations

import numpy as np

from peda.vocab import QUALITIES

#: The action rule (docs/datasets.md): probability of keeping the expert action (not
#: Swimmer) or of a uniform random action (Swimmer), and the range of the one scale factor.
P_FIRST_BRANCH = 0.35
SCALE_LOW, SCALE_HIGH = 0.35, 1.65


def random_first_branch(env_id: str) -> bool:
    """Whether ``env_id``'s amateur rule replaces the kept-expert branch by a uniform random
    action (D4MORL's Swimmer; ``amateur_random_actions`` of its registration)."""
    from peda.envs import get_spec

    return get_spec(env_id).amateur_random_actions


#: Branch codes returned by :meth:`ActionRule.branches`.
BRANCH_EXPERT, BRANCH_SCALED, BRANCH_RANDOM = 0, 1, 2


class ActionRule:
    """The expert / amateur action rule (``docs/datasets.md``; paper App. C).

    ``rule = ActionRule(env_id, quality)``; ``rule(expert_actions, noise) -> actions``:

    * ``expert_actions``: ``(B, act_dim)`` the selected policies' deterministic actions,
      unclipped (``Ensemble.act(..., clip=False)``): the rule clips last, so a scaled-down
      out-of-range action is scaled before it is clipped.
    * ``noise``: ``(B, rule.n_uniforms)`` independent ``U[0, 1)`` numbers, or a
      ``numpy.random.Generator`` to draw them from, or ``None`` (expert only).
      Column 0 picks the branch (``< 0.35``: first branch), column 1 gives the scale
      ``u = 0.35 + 1.3 * U``, columns ``2:`` (Swimmer only) the random action
      ``low + (high - low) * U``.
    * returns ``(B, act_dim)`` float64 actions, clipped to the action range: what is applied
      and stored.

    Expert: the action itself. Amateur (not Swimmer): with probability 0.35 the expert
    action, else the expert action times ONE scalar ``u ~ U(0.35, 1.65)``. Amateur Swimmer:
    with probability 0.35 a uniform random action, else the scaled expert action.
    """

    def __init__(self, env_id: str, quality: str, low=None, high=None,
                 p_first: float = P_FIRST_BRANCH, scale_low: float = SCALE_LOW,
                 scale_high: float = SCALE_HIGH):
        if quality not in QUALITIES:
            raise ValueError(f"unknown quality {quality!r}; expected one of {', '.join(QUALITIES)}")
        if low is None or high is None:
            from peda.envs import get_task
            from peda.envs.models import build_model

            get_task(env_id)
            model = build_model(env_id)
            low = model.actuator_ctrlrange[:, 0] if low is None else low
            high = model.actuator_ctrlrange[:, 1] if high is None else high
        self.env_id = env_id
        self.quality = quality
        self.low = np.asarray(low, dtype=np.float64).copy()
        self.high = np.asarray(high, dtype=np.float64).copy()
        self.act_dim = int(self.low.shape[0])
        self.p_first = float(p_first)
        self.scale_low, self.scale_high = float(scale_low), float(scale_high)
        self.random_branch = quality == "amateur" and random_first_branch(env_id)

    @property
    def n_uniforms(self) -> int:
        """How many ``U[0, 1)`` numbers one action needs (per row)."""
        if self.quality == "expert":
            return 0
        return 2 + (self.act_dim if self.random_branch else 0)

    def _noise(self, noise, n: int) -> np.ndarray:
        k = self.n_uniforms
        if isinstance(noise, np.random.Generator):
            return noise.random((n, k))
        if noise is None:
            if k:
                raise ValueError(f"the {self.quality} action rule needs noise (U[0,1) numbers "
                                 f"of shape (B, {k}) or a numpy Generator)")
            return np.zeros((n, 0))
        u = np.asarray(noise, dtype=np.float64)
        if u.shape != (n, k):
            raise ValueError(f"action-rule noise must have shape {(n, k)}, got {u.shape}")
        return u

    def branches(self, noise) -> np.ndarray:
        """Branch per row: 0 expert action, 1 scaled expert action, 2 random action."""
        u = np.asarray(noise, dtype=np.float64)
        if self.quality == "expert":
            return np.full(u.shape[0], BRANCH_EXPERT, dtype=np.int64)
        first = u[:, 0] < self.p_first
        return np.where(first, BRANCH_RANDOM if self.random_branch else BRANCH_EXPERT,
                        BRANCH_SCALED).astype(np.int64)

    def __call__(self, expert_actions, noise=None) -> np.ndarray:
        a = np.asarray(expert_actions, dtype=np.float64)
        if a.ndim != 2 or a.shape[1] != self.act_dim:
            raise ValueError(f"expert actions must have shape (B, {self.act_dim}), got {a.shape}")
        u = self._noise(noise, a.shape[0])
        if self.quality == "amateur":
            scale = self.scale_low + (self.scale_high - self.scale_low) * u[:, 1:2]
            scaled = a * scale
            first = (u[:, 0] < self.p_first)[:, None]
            if self.random_branch:
                rand = self.low + (self.high - self.low) * u[:, 2:]
                a = np.where(first, rand, scaled)
            else:
                a = np.where(first, a, scaled)
        return np.clip(a, self.low, self.high)


def rowwise_act(ens, obs, policy_ids) -> np.ndarray:
    """Unclipped deterministic actions of ``ens``, each row computed independently.

    :meth:`Ensemble.act` computes every row on its own (no BLAS), so a row's result does not
    depend on how many rows share the call; that is what makes collection independent of
    the batch size. The rule clips last, so the policy output is taken unclipped.
    """
    return ens.act(obs, policy_ids, clip=False)


#: Domain tag of the B row's amateur-noise stream: keeps it apart from the evaluation's
#: reset seeds drawn from the same user seed.
BEHAVIOR_NOISE_TAG = 0xA3A7


class BehaviorPolicy:
    """The behaviour ensemble behind the method contract, for the B row.

    ``reset`` picks the closest policy of every row's preference (Appendix B,
    ``Ensemble.select``); ``act`` applies the dataset's action rule
    (:class:`ActionRule`: expert = the deterministic action; amateur = with
    probability 0.35 the expert action (Swimmer: a uniform random one), else the expert
    action times one scalar ``u ~ U(0.35, 1.65)``; clipped last) to the policy's unclipped
    action, computed row by row (:func:`rowwise_act`) so a point's result does
    not depend on the lattice size. Targets are ignored; :meth:`conditioned_returns` gives
    the selected policies' recorded ``G``, which the evaluator stores as the B row's targets.
    """

    method = "behavior"

    def __init__(self, ensemble, quality: str = "expert", seed: int = 0):
        if quality not in QUALITIES:
            raise ValueError(f"unknown quality {quality!r}; expected one of {', '.join(QUALITIES)}")
        self.ensemble = ensemble
        self.quality = quality
        self.seed = int(seed)
        self.env_id = ensemble.env_id
        self.n_obj = ensemble.n_obj
        self.rule = ActionRule(ensemble.env_id, quality, ensemble.action_low, ensemble.action_high)
        self._ids = None
        self._rng = None

    def conditioned_returns(self, prefs) -> np.ndarray:
        return self.ensemble.G[self.ensemble.select(prefs)]

    def reset(self, prefs, targets=None) -> None:
        self._ids = self.ensemble.select(prefs)
        # A fresh stream per reset: the same evaluation gives the same amateur noise.
        self._rng = np.random.default_rng(np.random.SeedSequence([BEHAVIOR_NOISE_TAG, self.seed]))

    def act(self, obs, last_rewards=None, live=None) -> np.ndarray:
        # Every row, live or not: the amateur rule draws its noise for all rows, and
        # ``rowwise_act`` is cheap next to the physics.
        if self._ids is None:
            raise RuntimeError("BehaviorPolicy.act called before reset")
        expert = rowwise_act(self.ensemble, obs, self._ids)
        return self.rule(expert, self._rng if self.rule.n_uniforms else None)
