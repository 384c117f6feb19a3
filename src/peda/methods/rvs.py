"""MORvS(P) and MORvS: RvS (Emmons et al.) extended to vector returns (paper section 5,
"Multi-objective RvS"; Appendix E: context 1, no warm-up, 200K steps).

One MLP on the current step only: the normalised state, the preference ``w`` (MORvS(P)
only) and the preference-weighted *average* vector RTG ``w * g_t / (T_max - t)`` (MORvS
uses the average over the remaining steps; the model is fed the w-weighted RTG),
concatenated into one input. At test time the remaining steps are ``T_max - t``; in
training they are the same by default (``avg_rtg_steps="horizon"``), or the steps the
trajectory actually has left (``"remaining"``, the authors' training; the two differ only
on trajectories that terminated early). ``init="orthogonal"`` gives the authors' RvS
initialisation (docs/methods.md "Where we differ from the authors' code"). ``morvs_p_1d`` and
``morvs_1d`` feed the 1-dim ``w . g_t / n`` instead (``scalar_rtg``; paper appendix "Training
with 1-dim RTG").
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from peda.methods.base import BaseConfig, Learner, Policy, check_choice
from peda.methods.data import HORIZON, rtg_width, weighted_rtg
from peda.methods.nets import INITS, action_mse, mlp
from peda.methods.registry import register


#: Steps the training RTG is averaged over (``RvSConfig.avg_rtg_steps``).
AVG_RTG_STEPS = ("horizon", "remaining")


@dataclass
class RvSConfig(BaseConfig):
    warmup_steps: int = 0
    #: Hidden-layer initialisation (peda.methods.nets.INITS): ``torch`` (PyTorch's default),
    #: or the authors' orthogonal (gain sqrt 2, zero bias).
    init: str = INITS[0]
    #: Training average ``g_t / n``: n = ``T_max - t`` as at test time ("horizon") or the
    #: trajectory's steps left ("remaining", the authors' training).
    avg_rtg_steps: str = AVG_RTG_STEPS[0]
    #: Feed the 1-dim RTG ``w . g`` instead of the vector ``w * g`` (the ablation).
    scalar_rtg: bool = False

    def check(self) -> None:
        super().check()
        check_choice("init", self.init, INITS)
        check_choice("avg_rtg_steps", self.avg_rtg_steps, AVG_RTG_STEPS)


def rvs_net(cfg: RvSConfig, obs_dim: int, act_dim: int, n_obj: int) -> nn.Module:
    d = obs_dim + rtg_width(n_obj, cfg.scalar_rtg) + (n_obj if cfg.use_pref else 0)
    return mlp(d, act_dim, cfg.hidden, cfg.n_layer, cfg.dropout, tanh_out=True, init=cfg.init)


def rvs_input(s, w, g, t, use_pref: bool, horizon: int = HORIZON,
              steps_left: torch.Tensor | None = None, scalar_rtg: bool = False) -> torch.Tensor:
    """``[s, (w), w * g / n]`` (``w . g / n`` with ``scalar_rtg``); ``t`` is the step within
    the episode and ``n`` the steps left, ``T_max - t`` unless ``steps_left`` gives them."""
    if steps_left is None:
        steps_left = horizon - t.clamp(max=horizon - 1)
    avg = g / steps_left.to(g.dtype)[:, None]
    cond = weighted_rtg(avg, w, scalar_rtg)
    parts = [s, w, cond] if use_pref else [s, cond]
    return torch.cat(parts, dim=-1)


class RvSLearner(Learner):
    #: The loss reduces the last two dims only, so the trainer may stack seeds.
    stackable = True

    def build(self) -> nn.ModuleDict:
        d = self.data
        return nn.ModuleDict({"actor": rvs_net(self.cfg, d.obs_dim, d.act_dim, d.n_obj)})

    def sample(self, gen: torch.Generator) -> dict:
        d = self.data
        i = d.random_steps(self.cfg.batch_size, gen)
        left = d.end[i] - i if self.cfg.avg_rtg_steps == "remaining" else None
        x = rvs_input(d.obs[i], d.pref[i], d.rtg[i], d.t[i], self.cfg.use_pref, d.norm.horizon,
                      left, self.cfg.scalar_rtg)
        return {"x": x, "a": d.act[i]}

    def loss(self, batch: dict) -> torch.Tensor:
        return action_mse(self.nets["actor"](batch["x"]), batch["a"])


class RvSPolicy(Policy):
    config_cls = RvSConfig

    def build_net(self) -> nn.Module:
        return rvs_net(self.cfg, self.obs_dim, self.act_dim, self.n_obj)

    def _act(self, obs: torch.Tensor) -> torch.Tensor:
        t = torch.full((obs.shape[0],), self.t, dtype=torch.int64, device=self.device)
        return self.net(rvs_input(obs, self.w, self.g, t, self.cfg.use_pref, self.norm.horizon,
                                  scalar_rtg=self.cfg.scalar_rtg))


register("morvs_p", "MORvS(P)", RvSConfig, RvSLearner, RvSPolicy,
         "MLP on [s, w, w * average RTG]", use_pref=True)
register("morvs", "MORvS", RvSConfig, RvSLearner, RvSPolicy,
         "MLP on [s, w * average RTG], no separate preference input", use_pref=False)
register("morvs_p_1d", "MORvS(P) 1-dim", RvSConfig, RvSLearner, RvSPolicy,
         "MORvS(P) fed the 1-dim RTG w . (average RTG)", use_pref=True, scalar_rtg=True)
register("morvs_1d", "MORvS 1-dim", RvSConfig, RvSLearner, RvSPolicy,
         "MORvS fed the 1-dim RTG w . (average RTG)", use_pref=False, scalar_rtg=True)
