"""MORvS(P) and MORvS: RvS (Emmons et al.) extended to vector returns (paper section 5,
"Multi-objective RvS"; Appendix E: context 1, no warm-up, 200K steps).

One MLP on the current step only: the normalised state, the preference ``w`` (MORvS(P)
only) and the preference-weighted *average* vector RTG ``w * g_t / (T_max - t)`` (spec
/peda.md "Returns-to-go": MORvS uses the average over the remaining steps; the model is
fed the w-weighted RTG), concatenated into one input.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import torch
from torch import nn

from peda.methods.base import BaseConfig, Learner, Policy
from peda.methods.data import HORIZON
from peda.methods.nets import action_mse, mlp
from peda.methods.registry import register


@dataclass
class RvSConfig(BaseConfig):
    warmup_steps: int = 0

    PAPER_STEPS: ClassVar[dict] = {}  # 200K for every environment (the class default)
    # CPU profile (docs/methods.md "Budgets"), as BC's.
    CPU: ClassVar[dict] = {"steps": 1000, "hidden": 256, "dropout": 0.0, "lr": 1e-3}


def rvs_net(cfg: RvSConfig, obs_dim: int, act_dim: int, n_obj: int) -> nn.Module:
    d = obs_dim + n_obj + (n_obj if cfg.use_pref else 0)
    return mlp(d, act_dim, cfg.hidden, cfg.n_layer, cfg.dropout, tanh_out=True)


def rvs_input(s, w, g, t, use_pref: bool, horizon: int = HORIZON) -> torch.Tensor:
    """``[s, (w), w * g / (T_max - t)]``; ``t`` is the step within the episode."""
    avg = g / (horizon - t.clamp(max=horizon - 1)).to(g.dtype)[:, None]
    parts = [s, w, avg * w] if use_pref else [s, avg * w]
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
        x = rvs_input(d.obs[i], d.pref[i], d.rtg[i], d.t[i], self.cfg.use_pref, d.norm.horizon)
        return {"x": x, "a": d.act[i]}

    def loss(self, batch: dict) -> torch.Tensor:
        return action_mse(self.nets["actor"](batch["x"]), batch["a"])


class RvSPolicy(Policy):
    config_cls = RvSConfig

    def build_net(self) -> nn.Module:
        return rvs_net(self.cfg, self.obs_dim, self.act_dim, self.n_obj)

    def _act(self, obs: torch.Tensor) -> torch.Tensor:
        t = torch.full((obs.shape[0],), self.t, dtype=torch.int64, device=self.device)
        return self.net(rvs_input(obs, self.w, self.g, t, self.cfg.use_pref, self.norm.horizon))


register("morvs_p", "MORvS(P)", RvSConfig, RvSLearner, RvSPolicy,
         "MLP on [s, w, w * average RTG]", use_pref=True)
register("morvs", "MORvS", RvSConfig, RvSLearner, RvSPolicy,
         "MLP on [s, w * average RTG], no separate preference input", use_pref=False)
