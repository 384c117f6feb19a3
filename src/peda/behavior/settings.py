"""Behaviour-training settings: PPO defaults, per-environment overrides and extra runs.

:class:`BehaviorConfig` holds every setting of one training run; ``ENV_OVERRIDES`` says
where an environment departs from the defaults and why (``docs/behavior.md``);
``EXTRA_RUNS`` adds a few weights with other settings to an environment's ensemble. The
trainer (:mod:`peda.behavior.train`) reads these; ``peda train-behavior`` derives its flags
from :class:`BehaviorConfig`'s fields.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: Per-environment PPO settings that differ from the defaults, and why.
ENV_OVERRIDES: dict[str, dict] = {
    # Swimmer's forward objective needs a long horizon (calibration: gamma 0.9999 reached
    # (102, 61) at w=(1,0) in 300k steps, 0.995 does not learn to swim). Started from the
    # middle, every weight collapsed to "do nothing" (energy 150, speed ~0): standing still is
    # an easy optimum of the energy term. So training starts at the speed end, w = (1, 0), and
    # the other weights inherit a swimming gait through the warm start.
    #
    # Session 3 calibration (w = (1, 0), from scratch, one seed each, /tmp probes): with 8
    # envs x 512 steps, minibatch 256 and reward normalisation the top speed plateaus at
    # ~105-110 (also without reward normalisation: 110 at 425k steps; 4 envs x 512, minibatch
    # 64: 92 at 205k); RL Zoo's Swimmer setting (1 env x 2048 steps, minibatch 64, no reward
    # normalisation) reached 154 at 100k, 206 at 205k and 218 at 358k steps. Speed is the
    # Swimmer front's bottleneck (the paper's B needs a policy faster than ~217), so this
    # one runs with the Zoo setting.
    "MO-Swimmer-v2": {"gamma": 0.9999, "start_weight": [1.0, 0.0], "n_envs": 1,
                      "n_steps": 2048, "batch_size": 64, "norm_reward": False},
    # Walker2d showed the same collapse from the middle (speed ~500 = the alive bonus,
    # energy ~2494 of 2500: standing still), so it also starts at the speed end.
    # Tried in session 3 and not kept: 4 envs x 512 steps per update with minibatch 64. Its
    # probe at w = (1, 0) learned ~3x faster early (speed 1451 at 307k steps vs 590), but the
    # full run reached 64 % of B at 600k steps per weight (the default grid run: 62 % at ~0.7M,
    # 67 % at 1.5M); its log is data/behavior_train/MO-Walker2d-v2.minibatch64.log. What ships
    # is the grid run pooled with the extra run below (data/behavior/REPORT.md).
    "MO-Walker2d-v2": {"start_weight": [1.0, 0.0]},
    # Hopper-3obj is the Hopper body with the energy term split out as a third objective
    # (docs/behavior.md): trained from scratch, 100k steps per weight left every policy
    # falling early (1 % of the paper's B). Every weight starts instead from the trained
    # MO-Hopper-v2 policy that already scores best on its 3-objective scalarisation.
    "MO-Hopper-v3": {"init_from": "MO-Hopper-v2"},
}

#: Extra training runs per environment, each with its own settings (on top of the env's),
#: trained in ``WORK/ENV@NAME`` after the main run. Their archives join the main run's when
#: the ensemble is built: the non-dominated set of the union ships (PGMORL's archive, too,
#: collects every policy of every task). Used where one part of the front needs more or
#: other training than the grid run gives it.
EXTRA_RUNS: dict[str, dict[str, dict]] = {
    # Walker2d's grid run plateaus at speed ~1530-1570 at the speed end (1.75M steps per
    # weight, 68 % of B) and the front's missing area is there. Session 4: from scratch with
    # action noise std e^-1 (log_std_init -1, SB3 default e^0) the speed end learns a gait
    # that keeps more energy at the same speed, and keeps getting faster with more steps.
    "MO-Walker2d-v2": {
        "speed-end": {"weights": [[1.0, 0.0], [0.8, 0.2], [0.6, 0.4]], "log_std_init": -1.0,
                      "steps_per_weight": 4_000_000},
    },
}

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
        """The env's settings (``ENV_OVERRIDES``), those of its extra ``run`` if named, then
        ``overrides`` (None values ignored)."""
        from peda.envs.tasks import get_task

        get_task(env_id)
        kw = dict(ENV_OVERRIDES.get(env_id, {}))
        if run is not None:
            runs = EXTRA_RUNS.get(env_id, {})
            if run not in runs:
                raise ValueError(f"{env_id} has no extra training run {run!r}; known: "
                                 f"{', '.join(runs) or 'none'}")
            kw.update(runs[run])
        kw.update({k: v for k, v in overrides.items() if v is not None})
        return cls(env_id=env_id, **kw)

    def weight_grid(self) -> np.ndarray:
        from peda.envs.tasks import get_task
        from peda.preferences import simplex_grid

        n_obj = get_task(self.env_id).n_obj
        if self.weights is not None:
            w = np.asarray(self.weights, dtype=np.float64)
            if w.ndim != 2 or w.shape[1] != n_obj:
                raise ValueError(f"{self.env_id} has {n_obj} objectives; weights of shape "
                                 f"{w.shape} do not fit")
            return w
        return simplex_grid(n_obj, 5 if n_obj == 2 else 4)
