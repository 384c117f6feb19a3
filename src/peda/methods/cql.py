"""CQL(P) and CQL: conservative Q-learning (Kumar et al. 2020, CQL(H)) on a SAC-style
actor with twin Q networks (paper section 6 baselines; not in the authors' code, so implemented
here and its settings documented in docs/methods.md).

The MDP: states with ``w`` appended (CQL(P)) or states only (CQL), scalar reward
``w . r~`` with the trajectory's preference and the per-objective min-max normalised
reward (so objectives of different physical scale weigh as the preference says),
discount ``gamma``, bootstrapping cut on real terminations only (the 500-step cut is
not terminal). Critic loss: twin-Q Bellman error to the entropy-regularised target of
Polyak-averaged target critics plus ``cql_alpha`` times ``logsumexp_a Q(s, a) - Q(s, a_data)``,
the log-sum-exp estimated with ``n_action_samples`` uniform and current-policy actions
(importance-weighted). Actor: ``alpha log pi - min Q`` (after an optional behaviour-
cloning warm start of ``bc_steps``); ``alpha`` tuned to the target entropy ``-act_dim``. The policy acts with the deterministic ``tanh(mean)``; returns are
not an input, so the targets given to ``reset`` are ignored.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn

from peda.errors import ConfigKeyError
from peda.methods.base import BaseConfig, Learner, Policy, make_adamw
from peda.methods.nets import mlp
from peda.methods.registry import register

LOG_STD_MIN, LOG_STD_MAX = -5.0, 2.0
ACTION_EPS = 1e-4


@dataclass
class CQLConfig(BaseConfig):
    batch_size: int = 256
    hidden: int = 256
    dropout: float = 0.0
    weight_decay: float = 0.0
    #: Actor learning rate is ``lr``; these are the critics' and the temperature's.
    critic_lr: float = 3e-4
    alpha_lr: float = 1e-4
    gamma: float = 0.99
    tau: float = 0.005
    cql_alpha: float = 5.0
    n_action_samples: int = 10
    init_log_alpha: float = 0.0
    #: For the first ``bc_steps`` updates the actor maximises the likelihood of the data
    #: actions (plus the entropy term) instead of Q, as the CQL authors' code warm-starts
    #: its policy ("policy_eval_start"); critics learn from the start.
    bc_steps: int = 0
    #: Whether the warm start's loss keeps the entropy term ``alpha log pi`` beside the
    #: likelihood, as the CQL authors' warm start does. ``alpha`` starts at
    #: ``exp(init_log_alpha)`` and its rate moves it slowly, so in a run of a few thousand
    #: steps the term stays near its starting weight and the actor clones the data actions
    #: only loosely (docs/decisions.md).
    bc_entropy: bool = True
    #: Whether the Bellman target subtracts ``alpha * log pi`` of the next action (SAC's
    #: soft backup). The CQL authors' default backs up without it ("backup_entropy" off):
    #: with ``alpha`` near 1 and a weighted reward <= 1 per step the term can outweigh
    #: the reward.
    backup_entropy: bool = True

    def check(self) -> None:
        super().check()
        if not 0 <= self.gamma < 1:
            raise ConfigKeyError("gamma", f"config gamma must be in [0, 1), got {self.gamma}")
        if not 0 < self.tau <= 1:
            raise ConfigKeyError("tau", f"config tau must be in (0, 1], got {self.tau}")
        if self.n_action_samples < 1:
            raise ConfigKeyError("n_action_samples",
                                 f"config n_action_samples must be >= 1, "
                                 f"got {self.n_action_samples}")
        if self.bc_steps < 0:
            raise ConfigKeyError("bc_steps", f"config bc_steps must be >= 0, got {self.bc_steps}")
        if self.cql_alpha < 0:
            raise ConfigKeyError("cql_alpha", f"config cql_alpha must be >= 0, got {self.cql_alpha}")


class Actor(nn.Module):
    """Tanh-Gaussian policy head on an MLP: ``forward`` returns mean and log-std."""

    def __init__(self, cfg: CQLConfig, in_dim: int, act_dim: int):
        super().__init__()
        self.body = mlp(in_dim, 2 * act_dim, cfg.hidden, cfg.n_layer, cfg.dropout)

    def forward(self, s):
        mean, log_std = self.body(s).chunk(2, dim=-1)
        return mean, log_std.clamp(LOG_STD_MIN, LOG_STD_MAX)

    def sample(self, s):
        """Reparameterised action in (-1, 1) and its log-density."""
        mean, log_std = self(s)
        std = log_std.exp()
        u = mean + std * torch.randn_like(mean)
        a = torch.tanh(u)
        logp = (-0.5 * ((u - mean) / std) ** 2 - log_std - 0.5 * math.log(2 * math.pi)).sum(-1)
        # Change of variables through tanh, the numerically stable form.
        logp = logp - (2 * (math.log(2) - u - nn.functional.softplus(-2 * u))).sum(-1)
        return a, logp

    def deterministic(self, s):
        return torch.tanh(self(s)[0])

    def log_prob(self, s, a):
        """Log-density of given actions in (-1, 1) (data actions, for the warm start)."""
        mean, log_std = self(s)
        # Data actions on the boundary (clipped) would have infinite pre-tanh value.
        u = torch.atanh(a.clamp(-1 + ACTION_EPS, 1 - ACTION_EPS))
        logp = (-0.5 * ((u - mean) / log_std.exp()) ** 2 - log_std - 0.5 * math.log(2 * math.pi))
        return (logp - (2 * (math.log(2) - u - nn.functional.softplus(-2 * u)))).sum(-1)


class QNet(nn.Module):
    def __init__(self, cfg: CQLConfig, in_dim: int, act_dim: int):
        super().__init__()
        self.body = mlp(in_dim + act_dim, 1, cfg.hidden, cfg.n_layer, 0.0)

    def forward(self, s, a):
        return self.body(torch.cat([s, a], dim=-1)).squeeze(-1)


class Scalar(nn.Module):
    def __init__(self, value: float):
        super().__init__()
        self.value = nn.Parameter(torch.tensor(float(value)))


def state_dim(cfg, obs_dim, n_obj):
    return obs_dim + (n_obj if cfg.use_pref else 0)


def cql_actor(cfg: CQLConfig, obs_dim: int, act_dim: int, n_obj: int) -> Actor:
    """The actor of CQL(P) / CQL, as the learner trains it and the policy loads it."""
    return Actor(cfg, state_dim(cfg, obs_dim, n_obj), act_dim)


class CQLLearner(Learner):
    def build(self) -> nn.ModuleDict:
        d, c = self.data, self.cfg
        sd = state_dim(c, d.obs_dim, d.n_obj)
        nets = nn.ModuleDict({"actor": cql_actor(c, d.obs_dim, d.act_dim, d.n_obj),
                              "q1": QNet(c, sd, d.act_dim),
                              "q2": QNet(c, sd, d.act_dim), "log_alpha": Scalar(c.init_log_alpha)})
        nets["q1_t"] = QNet(c, sd, d.act_dim)
        nets["q2_t"] = QNet(c, sd, d.act_dim)
        nets["q1_t"].load_state_dict(nets["q1"].state_dict())
        nets["q2_t"].load_state_dict(nets["q2"].state_dict())
        for k in ("q1_t", "q2_t"):
            nets[k].requires_grad_(False)
        self.target_entropy = -float(d.act_dim)
        return nets

    def build_optimizers(self) -> str:
        n, c = self.nets, self.cfg
        self.opts["actor"], kind = make_adamw(n["actor"].parameters(), c.lr, c.weight_decay,
                                              self.device)
        self.opts["critic"], _ = make_adamw(list(n["q1"].parameters()) + list(n["q2"].parameters()),
                                            c.critic_lr, c.weight_decay, self.device)
        self.opts["alpha"], _ = make_adamw(n["log_alpha"].parameters(), c.alpha_lr, 0.0, self.device)
        return kind

    def sample(self, gen: torch.Generator) -> dict:
        d = self.data
        i = d.random_steps(self.cfg.batch_size, gen)
        w = d.pref[i]
        s, s2 = d.obs[i], d.next_obs[i]
        if self.cfg.use_pref:
            s, s2 = torch.cat([s, w], -1), torch.cat([s2, w], -1)
        return {"s": s, "a": d.act[i], "r": (w * d.rew[i]).sum(-1), "s2": s2, "done": d.done[i]}

    def update(self, b: dict) -> dict:
        n, c = self.nets, self.cfg
        actor, q1, q2 = n["actor"], n["q1"], n["q2"]
        alpha = n["log_alpha"].value.exp().detach()
        B, N = b["s"].shape[0], c.n_action_samples
        with self.autocast():
            with torch.no_grad():
                a2, logp2 = actor.sample(b["s2"])
                q_t = torch.minimum(n["q1_t"](b["s2"], a2), n["q2_t"](b["s2"], a2))
                if c.backup_entropy:
                    q_t = q_t - alpha * logp2
                y = b["r"] + c.gamma * (1 - b["done"]) * q_t.float()
                s_rep = b["s"].repeat_interleave(N, 0)
                s2_rep = b["s2"].repeat_interleave(N, 0)
                a_rand = torch.rand(B * N, b["a"].shape[1], device=self.device) * 2 - 1
                logp_rand = torch.full((B * N,), -b["a"].shape[1] * math.log(2.0), device=self.device)
                a_cur, logp_cur = actor.sample(s_rep)
                a_nxt, logp_nxt = actor.sample(s2_rep)
                s_all = torch.cat([s_rep, s_rep, s_rep])
                a_all = torch.cat([a_rand, a_cur, a_nxt])
                logp_all = torch.cat([logp_rand, logp_cur, logp_nxt])
            critic_loss, bellman, gap = 0.0, 0.0, 0.0
            for q in (q1, q2):
                q_data = q(b["s"], b["a"]).float()
                q_ood = (q(s_all, a_all).float() - logp_all).view(3, B, N).permute(1, 0, 2)
                lse = torch.logsumexp(q_ood.reshape(B, 3 * N), dim=1) - math.log(3 * N)
                be = ((q_data - y) ** 2).mean()
                g = (lse - q_data).mean()
                critic_loss = critic_loss + be + c.cql_alpha * g
                bellman, gap = bellman + be.detach(), gap + g.detach()
        self._step("critic", critic_loss, list(q1.parameters()) + list(q2.parameters()))

        with self.autocast():
            a_pi, logp_pi = actor.sample(b["s"])
            if self.step < c.bc_steps:
                nll = -actor.log_prob(b["s"], b["a"]).float()
                actor_loss = (alpha * logp_pi + nll).mean() if c.bc_entropy else nll.mean()
            else:
                q_pi = torch.minimum(q1(b["s"], a_pi), q2(b["s"], a_pi)).float()
                actor_loss = (alpha * logp_pi - q_pi).mean()
        self._step("actor", actor_loss, list(actor.parameters()))
        self.after_actor_step()
        alpha_loss = -(n["log_alpha"].value * (logp_pi.detach() + self.target_entropy)).mean()
        self._step("alpha", alpha_loss, [n["log_alpha"].value])
        self.step += 1
        # Critic gradients from the actor loss were accumulated; drop them.
        for p in list(q1.parameters()) + list(q2.parameters()):
            p.grad = None
        with torch.no_grad():
            for src, dst in (("q1", "q1_t"), ("q2", "q2_t")):
                ps, pt = list(n[src].parameters()), list(n[dst].parameters())
                torch._foreach_lerp_(pt, ps, c.tau)
        return {"loss": critic_loss.detach(), "lr": c.lr, "bellman": bellman / 2, "cql_gap": gap / 2,
                "actor_loss": actor_loss.detach(), "alpha": alpha}

    def _step(self, name: str, loss: torch.Tensor, params: list) -> None:
        opt = self.opts[name]
        opt.zero_grad(set_to_none=True)
        loss.backward()
        if self.cfg.grad_clip > 0:
            torch.nn.utils.clip_grad_norm_(params, self.cfg.grad_clip, foreach=True)
        opt.step()


class CQLPolicy(Policy):
    conditions_on_return = False
    config_cls = CQLConfig

    def build_net(self) -> nn.Module:
        return cql_actor(self.cfg, self.obs_dim, self.act_dim, self.n_obj)

    def _act(self, obs: torch.Tensor) -> torch.Tensor:
        s = torch.cat([obs, self.w], dim=-1) if self.cfg.use_pref else obs
        return self.net.deterministic(s)


register("cql_p", "CQL(P)", CQLConfig, CQLLearner, CQLPolicy,
         "conservative Q-learning on [s, w], reward w . r", use_pref=True)
register("cql", "CQL", CQLConfig, CQLLearner, CQLPolicy,
         "conservative Q-learning on s, reward w . r", use_pref=False)
