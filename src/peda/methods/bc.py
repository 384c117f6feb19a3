"""BC(P) and BC: behaviour cloning from the last K states (paper section 6 baselines,
Appendix E: K = 20, warm-up 4,000 steps, 200K steps; docs/methods.md).

The MLP sees the last ``K`` normalised states, flattened, zero-padded on the left at the
start of an episode; BC(P) appends the preference ``w`` to every state, BC sees states
only. Neither conditions on returns, so the targets given to ``reset`` are ignored.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from peda.errors import ConfigKeyError
from peda.methods.base import BaseConfig, Learner, Policy
from peda.methods.nets import action_mse, mlp
from peda.methods.registry import register


@dataclass
class BCConfig(BaseConfig):
    warmup_steps: int = 4000
    #: Context length K: states stacked as input.
    context: int = 20

    def check(self) -> None:
        super().check()
        if self.context < 1:
            raise ConfigKeyError("context", f"config context must be >= 1, got {self.context}")


def state_input_dim(obs_dim: int, n_obj: int, use_pref: bool) -> int:
    return obs_dim + (n_obj if use_pref else 0)


def bc_net(cfg: BCConfig, obs_dim: int, act_dim: int, n_obj: int) -> nn.Module:
    d = state_input_dim(obs_dim, n_obj, cfg.use_pref)
    return mlp(cfg.context * d, act_dim, cfg.hidden, cfg.n_layer, cfg.dropout, tanh_out=True)


class BCLearner(Learner):
    #: The loss reduces the last two dims only, so the trainer may stack seeds.
    stackable = True

    def build(self) -> nn.ModuleDict:
        d = self.data
        self.offsets = torch.arange(self.cfg.context, device=self.device) - (self.cfg.context - 1)
        return nn.ModuleDict({"actor": bc_net(self.cfg, d.obs_dim, d.act_dim, d.n_obj)})

    def sample(self, gen: torch.Generator) -> dict:
        d = self.data
        last = d.random_steps(self.cfg.batch_size, gen)
        idx = last[:, None] + self.offsets              # (B, K): steps t-K+1 .. t
        valid = idx >= d.start[last][:, None]           # before the episode start: padding
        idx = torch.where(valid, idx, d.start[last][:, None])
        s = d.obs[idx]
        if self.cfg.use_pref:
            s = torch.cat([s, d.pref[last][:, None].expand(-1, idx.shape[1], -1)], dim=-1)
        s = s * valid[..., None]
        return {"x": s.flatten(1), "a": d.act[last]}

    def loss(self, batch: dict) -> torch.Tensor:
        return action_mse(self.nets["actor"](batch["x"]), batch["a"])


class BCPolicy(Policy):
    conditions_on_return = False
    config_cls = BCConfig

    def build_net(self) -> nn.Module:
        return bc_net(self.cfg, self.obs_dim, self.act_dim, self.n_obj)

    def _reset_context(self, B: int) -> None:
        d = state_input_dim(self.obs_dim, self.n_obj, self.cfg.use_pref)
        self.hist = torch.zeros(B, self.cfg.context, d, device=self.device)

    def _act(self, obs: torch.Tensor) -> torch.Tensor:
        x = torch.cat([obs, self.w], dim=-1) if self.cfg.use_pref else obs
        self.hist = torch.cat([self.hist[:, 1:], x[:, None]], dim=1)
        return self.net(self.hist.flatten(1))


register("bc_p", "BC(P)", BCConfig, BCLearner, BCPolicy,
         "behaviour cloning on the last K states with w appended", use_pref=True)
register("bc", "BC", BCConfig, BCLearner, BCPolicy,
         "behaviour cloning on the last K states, no preference", use_pref=False)
