"""Behaviour-training settings: PPO defaults, per-environment overrides and extra runs.

:class:`BehaviorConfig` holds every setting of one training run; each environment's module
declares where it departs from the defaults (:func:`env_settings`) and any extra runs that
add a few weights with other settings to its ensemble (:func:`extra_runs`). The trainer
(:mod:`peda.behavior.train`) reads these; ``peda train-behavior`` derives its flags from
:class:`BehaviorConfig`'s fields.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def env_settings(env_id: str) -> dict:
    """Where ``env_id``'s behaviour training departs from :class:`BehaviorConfig`'s defaults,
    as its module declares (``behavior=`` of :func:`peda.envs.registry.register_env`; why,
    there and in ``docs/behavior.md``)."""
    from peda.envs import get_spec

    return dict(get_spec(env_id).behavior)


def extra_runs(env_id: str) -> dict[str, dict]:
    """``env_id``'s extra training runs, name -> settings on top of :func:`env_settings`
    (``behavior_runs=`` of its registration), trained in ``WORK/ENV@NAME`` after the main
    run. Their archives join the main run's when the ensemble is built: the non-dominated
    set of the union ships (PGMORL's archive, too, collects every policy of every task)."""
    from peda.envs import get_spec

    return {name: dict(run) for name, run in get_spec(env_id).behavior_runs.items()}


RUN_SEPARATOR = "@"


def _setting(default, help: str):
    """A :class:`BehaviorConfig` field with its ``peda train-behavior`` help text."""
    return field(default=default, metadata={"help": help})


@dataclass
class BehaviorConfig:
    """PPO and archive settings. Defaults follow PGMORL (``docs/behavior.md``).

    Every field but ``env_id`` is a ``peda train-behavior`` flag of the same name
    (``--steps-per-weight``, ...); the help texts are the fields' metadata.
    """

    env_id: str
    steps_per_weight: int = _setting(1_000_000, "env steps each weight is trained for")
    snapshot_every: int = _setting(50_000, "env steps between archive snapshots")
    round_steps: int = _setting(250_000, "train all weights in rounds of this many steps each")
    n_envs: int = _setting(8, "environments per PPO rollout")
    n_steps: int = _setting(512, "steps per environment per PPO rollout")
    batch_size: int = _setting(256, "PPO minibatch size")
    n_epochs: int = _setting(10, "PPO epochs per rollout")
    learning_rate: float = _setting(3e-4, "Adam learning rate")
    gamma: float = _setting(0.995, "discount factor")
    norm_reward: bool = _setting(True, "scale rewards by the running std of the discounted "
                                       "return (SB3 VecNormalize)")
    gae_lambda: float = _setting(0.95, "GAE lambda")
    clip_range: float = _setting(0.2, "PPO clip range")
    ent_coef: float = _setting(0.0, "entropy bonus coefficient")
    max_grad_norm: float = _setting(0.5, "gradient-norm clip")
    vf_coef: float = _setting(0.5, "value-loss coefficient")
    # Only exploration changes: the shipped actor is the deterministic mean.
    log_std_init: float = _setting(0.0, "initial log-std of the policy's action noise "
                                        "(SB3 default 0)")
    hidden: tuple[int, ...] = _setting((64, 64), "hidden layer sizes of actor and critic")
    eval_episodes: int = _setting(5, "episodes per archive evaluation")
    max_policies: int = _setting(150, "most policies kept in the ensemble")
    seed: int = _setting(0, "random seed")
    weights: list[list[float]] | None = _setting(
        None, "train these preference weights instead of the env's PGMORL grid")
    start_weight: list[float] | None = _setting(
        None, "the weight trained first, from scratch (default: the simplex centre)")
    # See BehaviorTrainer.cross_env_parents.
    init_from: str | None = _setting(
        None, "another environment with the same body whose trained work directory (a "
              "sibling under the same work root) seeds every weight")
    torch_threads: int = _setting(1, "torch threads")

    @classmethod
    def for_env(cls, env_id: str, run: str | None = None, **overrides) -> "BehaviorConfig":
        """The env's settings (:func:`env_settings`), those of its extra ``run`` if named,
        then ``overrides`` (None values ignored)."""
        kw = env_settings(env_id)
        if run is not None:
            runs = extra_runs(env_id)
            if run not in runs:
                raise ValueError(f"{env_id} has no extra training run {run!r}; known: "
                                 f"{', '.join(runs) or 'none'}")
            kw.update(runs[run])
        kw.update({k: v for k, v in overrides.items() if v is not None})
        return cls(env_id=env_id, **kw)

    def weight_grid(self) -> np.ndarray:
        from peda.envs import get_task
        from peda.preferences import simplex_grid

        n_obj = get_task(self.env_id).n_obj
        if self.weights is not None:
            w = np.asarray(self.weights, dtype=np.float64)
            if w.ndim != 2 or w.shape[1] != n_obj:
                raise ValueError(f"{self.env_id} has {n_obj} objectives; weights of shape "
                                 f"{w.shape} do not fit")
            return w
        return simplex_grid(n_obj, 5 if n_obj == 2 else 4)
