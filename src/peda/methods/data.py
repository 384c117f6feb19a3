"""Training arrays of a dataset, precomputed once: normalised states, actions, rewards,
full-episode vector returns-to-go, and per-step trajectory bounds for vectorised sampling.

Paper section 5 ("Multi-objective returns-to-go", normalisation); docs/methods.md
"Normalisation", where the choices that differ from the authors' code are listed:

* vector RTG ``g_t = sum_{t' >= t} r_t'`` to the end of the episode (not of the
  20-step window, as the authors' code did);
* rewards (``reward_norm``): per-objective min-max over all training steps (default; the
  paper's "normalised" returns), ``r~ = (r - r_min) / (r_max - r_min)``, or the authors'
  released setting, raw rewards / 1000 (``"scale"``). Either way the RTG is the sum of
  normalised rewards, so decreasing the target by the normalised reward at test time is
  exact, and a raw-unit return target ``G`` for an episode of the horizon ``T_max = 500``
  becomes ``(G - T_max r_min) / (r_max - r_min)``;
* states (``state_norm``): ``clip((s - mean) / std, -10, 10)`` with the training data's
  mean and std (default; the paper does not say), or with fixed behaviour-policy statistics
  as the authors' code (``"behavior"``: pooled over the shipped ensemble's policies);
* actions: mapped linearly from the environment's action range to ``[-1, 1]`` (the
  tanh output of every network is mapped back).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from peda.vocab import MAX_EPISODE_STEPS

#: Episode horizon of every D4MORL environment (the episode limit of peda.vocab).
HORIZON = MAX_EPISODE_STEPS
#: Where the state statistics come from (``BaseConfig.state_norm``); the first is the default.
STATE_NORMS = ("data", "behavior")
#: How rewards are normalised (``BaseConfig.reward_norm``); the first is the default.
REWARD_NORMS = ("minmax", "scale")
#: The authors' divisor of raw rewards and returns when reward normalisation is off.
REWARD_SCALE = 1000.0
_STD_EPS = 1e-6
_RANGE_EPS = 1e-8


@dataclass
class Normaliser:
    state_mean: torch.Tensor
    state_std: torch.Tensor
    reward_min: torch.Tensor
    reward_max: torch.Tensor
    act_low: torch.Tensor
    act_high: torch.Tensor
    horizon: int = HORIZON

    @property
    def reward_range(self) -> torch.Tensor:
        r = self.reward_max - self.reward_min
        # A constant objective would divide by zero; treat its range as 1.
        return torch.where(r > _RANGE_EPS, r, torch.ones_like(r))

    def obs(self, s: torch.Tensor) -> torch.Tensor:
        return ((s - self.state_mean) / self.state_std).clamp(-10.0, 10.0)

    def reward(self, r: torch.Tensor) -> torch.Tensor:
        return (r - self.reward_min) / self.reward_range

    def target(self, G: torch.Tensor) -> torch.Tensor:
        """Raw-unit return target -> normalised RTG at t = 0 (an episode of ``horizon`` steps)."""
        return (G - self.horizon * self.reward_min) / self.reward_range

    def action_in(self, a: torch.Tensor) -> torch.Tensor:
        c, h = (self.act_high + self.act_low) / 2, (self.act_high - self.act_low) / 2
        return ((a - c) / h).clamp(-1.0, 1.0)

    def action_out(self, a: torch.Tensor) -> torch.Tensor:
        c, h = (self.act_high + self.act_low) / 2, (self.act_high - self.act_low) / 2
        return c + h * a

    def to_json(self) -> dict:
        return {"state_mean": self.state_mean.tolist(), "state_std": self.state_std.tolist(),
                "reward_min": self.reward_min.tolist(), "reward_max": self.reward_max.tolist(),
                "act_low": self.act_low.tolist(), "act_high": self.act_high.tolist(),
                "horizon": int(self.horizon)}

    @classmethod
    def from_json(cls, d: dict, device="cpu") -> "Normaliser":
        t = {k: torch.tensor(d[k], dtype=torch.float32, device=device)
             for k in ("state_mean", "state_std", "reward_min", "reward_max", "act_low", "act_high")}
        return cls(**t, horizon=int(d.get("horizon", HORIZON)))

    @classmethod
    def from_dataset(cls, ds, act_low, act_high, state_norm: str = STATE_NORMS[0],
                     reward_norm: str = REWARD_NORMS[0]) -> "Normaliser":
        """The normalisation of ``ds`` under the choices of :data:`STATE_NORMS` and
        :data:`REWARD_NORMS` (module docstring)."""
        if state_norm == "data":
            obs = ds.observations.astype(np.float64)
            mean, std = obs.mean(axis=0), obs.std(axis=0) + _STD_EPS
        elif state_norm == "behavior":
            mean, std = behavior_state_stats(ds)
        else:
            raise ValueError(f"unknown state_norm {state_norm!r}; expected one of "
                             f"{', '.join(STATE_NORMS)}")
        if reward_norm == "minmax":
            rmin, rmax = ds.raw_rewards.min(axis=0), ds.raw_rewards.max(axis=0)
        elif reward_norm == "scale":
            rmin, rmax = np.zeros(ds.n_obj), np.full(ds.n_obj, REWARD_SCALE)
        else:
            raise ValueError(f"unknown reward_norm {reward_norm!r}; expected one of "
                             f"{', '.join(REWARD_NORMS)}")
        f = lambda a: torch.tensor(np.asarray(a), dtype=torch.float32)  # noqa: E731
        return cls(f(mean), f(std), f(rmin), f(rmax), f(act_low), f(act_high))


def behavior_state_stats(ds, root=None) -> tuple[np.ndarray, np.ndarray]:
    """State mean and std of the behaviour ensemble that collected ``ds``: the equal-weight
    mixture of its policies' running observation statistics (the analogue of the authors'
    fixed behaviour-policy statistics). The ensemble must be the one the dataset records."""
    from peda.behavior.ensemble import EnsembleError, load_ensemble

    try:
        ens = load_ensemble(ds.env_id, root=root)
    except EnsembleError as e:
        raise ValueError(f"state_norm=behavior: {e}") from None
    recorded = (ds.meta.get("behavior") or {}).get("policies_sha256")
    if recorded is not None and recorded != ens.meta.get("policies_sha256"):
        raise ValueError(f"state_norm=behavior: dataset {ds.env_id} was collected by another "
                         f"behaviour ensemble than the one in data/behavior/{ds.env_id}")
    mean = ens.obs_mean.mean(axis=0)
    var = (ens.obs_var + ens.obs_mean**2).mean(axis=0) - mean**2
    return mean, np.sqrt(np.maximum(var, 0.0)) + _STD_EPS


def env_action_bounds(env_id: str) -> tuple[np.ndarray, np.ndarray]:
    from peda.envs import make

    env = make(env_id)
    try:
        return (np.asarray(env.action_space.low, np.float64),
                np.asarray(env.action_space.high, np.float64))
    finally:
        env.close()


def check_dataset_env(ds) -> None:
    """A dataset whose shapes do not match its environment is the wrong environment's."""
    from peda.envs import get_task

    task = get_task(ds.env_id)
    low, _ = env_action_bounds(ds.env_id)
    if ds.obs_dim != task.obs_dim or ds.act_dim != low.shape[0] or ds.n_obj != task.n_obj:
        raise ValueError(
            f"dataset says env {ds.env_id} but has obs_dim {ds.obs_dim}, act_dim {ds.act_dim}, "
            f"n_obj {ds.n_obj}; {ds.env_id} has {task.obs_dim}, {low.shape[0]}, {task.n_obj}")


class TrainData:
    """Device tensors of one dataset, indexed by global step ``0..N-1``.

    ``obs``, ``next_obs`` (normalised), ``act`` (in [-1, 1]), ``rew`` (normalised),
    ``rtg`` (full-episode sum of normalised rewards), ``pref`` (the trajectory's w on each
    of its steps), ``t`` (step within the trajectory), ``start``/``end`` (the
    trajectory's first step and one past its last), ``done`` (1.0 on real terminations;
    the 500-step cut is not a terminal for bootstrapping).
    """

    def __init__(self, ds, norm: Normaliser, device="cpu"):
        self.norm = norm
        self.n_steps, self.n_traj = ds.n_steps, ds.n_traj
        self.obs_dim, self.act_dim, self.n_obj = ds.obs_dim, ds.act_dim, ds.n_obj
        lengths, starts = ds.lengths.astype(np.int64), ds.starts.astype(np.int64)
        traj = np.repeat(np.arange(ds.n_traj), lengths)
        start = starts[traj]
        end = start + lengths[traj]
        t = np.arange(ds.n_steps) - start
        rmin = norm.reward_min.numpy().astype(np.float64)
        rrange = norm.reward_range.numpy().astype(np.float64)
        rew = (ds.raw_rewards - rmin) / rrange
        # Reverse cumulative sum per trajectory in one pass (float64 keeps the difference exact
        # enough): rtg[s] = sum_{s' = s}^{end-1} rew[s'].
        csum = np.cumsum(rew, axis=0)
        rtg = csum[end - 1] - csum + rew
        nxt = np.empty_like(ds.observations)
        nxt[:-1] = ds.observations[1:]
        nxt[starts + lengths - 1] = ds.final_observations

        dev = torch.device(device)
        f32 = lambda a: torch.as_tensor(np.ascontiguousarray(a), dtype=torch.float32).to(dev)  # noqa: E731
        i64 = lambda a: torch.as_tensor(np.ascontiguousarray(a), dtype=torch.int64).to(dev)  # noqa: E731
        mean, std = norm.state_mean.numpy(), norm.state_std.numpy()
        self.obs = f32(np.clip((ds.observations - mean) / std, -10, 10))
        self.next_obs = f32(np.clip((nxt - mean) / std, -10, 10))
        self.act = norm.action_in(f32(ds.actions).cpu()).to(dev)
        self.rew = f32(rew)
        self.rtg = f32(rtg)
        self.pref = f32(ds.preferences[traj])
        self.t = i64(np.minimum(t, HORIZON - 1))
        self.start, self.end = i64(start), i64(end)
        self.done = f32(ds.terminals)

    def random_steps(self, n: int, gen: torch.Generator) -> torch.Tensor:
        """``n`` step indices, uniform over all steps (trajectories weighted by length)."""
        # The generator lives on the CPU so the stream is the same whatever the device.
        return torch.randint(0, self.n_steps, (n,), generator=gen).to(self.obs.device)


def rtg_width(n_obj: int, scalar_rtg: bool) -> int:
    """Columns of the return condition a network is fed (see :func:`weighted_rtg`)."""
    return 1 if scalar_rtg else n_obj


def weighted_rtg(g: torch.Tensor, w: torch.Tensor, scalar_rtg: bool) -> torch.Tensor:
    """The return condition: the preference-weighted vector RTG ``w * g`` (paper section 5),
    or, for the 1-dim RTG ablation (paper appendix "Training with 1-dim RTG"), its sum
    ``w . g`` as one column. Acting decreases ``g`` by the normalised reward vector, so the
    1-dim target is decreased by the weighted reward ``w . r``."""
    wg = g * w
    return wg.sum(dim=-1, keepdim=True) if scalar_rtg else wg
