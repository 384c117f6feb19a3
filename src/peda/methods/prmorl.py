"""PRMORL: policy-regularized offline multi-objective RL (Lin, Yu, Liu, Wu, AAMAS 2024,
arXiv 2401.02244), its TD3+BC instantiation, and two ablations (docs/methods.md "PRMORL").

One actor and one pair of critics serve every preference ("preference-conditioned
scalarized update"): both take ``[s, w, beta]``, where ``w`` is the objective preference
and ``beta`` in ``[reg_weight_min, 1]`` the weight of the policy regularisation. The
regularisation weight is an *input* so that it can be chosen per preference at deployment
("Regularization Weight Adaptation").

Read top to bottom:

1. *Behaviour-preference filtering* (the paper's answer to preference-inconsistent
   demonstrations). A demonstration is only useful for preferences close to the one
   its behaviour actually followed. That behaviour preference is approximated by the
   trajectory's L1-normalised return vector, :func:`behaviour_preferences`. Each sampled
   transition is trained with a preference on the great circle from its behaviour
   preference towards a uniformly random one, ``pref_rotation`` of the way
   (:func:`rotate_towards`): 0 keeps exactly the behaviour preference, so a transition is
   never paired with a preference it is inconsistent with; 1 is no filtering (every
   transition for every preference, the ``prmorl_nofilter`` ablation).
2. *Critic*: twin vector critics ``Q(s, w, beta, a)`` with one output per objective, trained
   on the per-objective min-max normalised reward ``r~``. The TD3 target takes, per sample,
   the one of the two target critics whose scalarisation ``w . Q`` is smaller (the
   multi-objective clipped double-Q), with the target actor's clipped-noise next action.
3. *Actor* (every ``policy_freq`` critic steps): the TD3+BC loss with the regularisation
   weighted by ``beta`` (:func:`actor_loss`)::

       L = mean[ (1 - beta) * (-w . Q1(s, pi) / mean|w . Q1(s, pi)|)
                 + beta * bc_weight * mean_j (pi_j - a_j)^2 ]

   ``1 / mean|w . Q|`` (detached) is TD3+BC's normaliser of the Q term. Then the targets
   move by Polyak averaging (``tau``).
4. *Regularisation weight adaptation* at deployment: per target preference a Gaussian over
   the pre-squash regularisation weight ``x`` (``beta = reg_weight_min + (1 -
   reg_weight_min) (tanh x + 1) / 2``) is improved from the scalarised returns of a few
   deployment episodes (:func:`adapt_step`), then the policy acts with its mean. The
   evaluator runs these episodes first (``Policy.adaptation_rounds``, docs/evaluation.md
   "Deployment-time adaptation"). Without adaptation (``prmorl_noadapt``) beta is the
   centre of the initial distribution, ``(1 + reg_weight_min) / 2``.

The class defaults are the settings of the authors' D4MORL TD3+BC runs (docs/methods.md
"PRMORL" lists them with their source); config/prmorl.yaml sizes them for a 2-core CPU.
Returns are not an input, so the targets given to ``reset`` are ignored.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from peda.errors import ConfigKeyError
from peda.methods.base import BaseConfig, Learner, Policy, make_adamw
from peda.methods.nets import mlp
from peda.methods.registry import register

#: The deployment search keeps the spread of the weight's distribution in this range of
#: log standard deviations, so it neither collapses before the last round nor spreads
#: beyond the squashing's useful range.
ADAPT_LOG_STD_RANGE = (-3.0, 0.0)


@dataclass
class PRMORLConfig(BaseConfig):
    batch_size: int = 256
    #: The authors' networks: three ReLU layers of 400 units, then the output layer.
    hidden: int = 400
    n_layer: int = 3
    dropout: float = 0.0
    weight_decay: float = 0.0
    #: Actor learning rate is ``lr``; this is the critics'.
    lr: float = 3e-4
    critic_lr: float = 3e-4
    #: The authors clip both networks' gradients at norm 100 in their TD3+BC runs.
    grad_clip: float = 100.0
    steps: int = 1_000_000
    gamma: float = 0.995
    tau: float = 0.005
    policy_noise: float = 0.2
    noise_clip: float = 0.5
    policy_freq: int = 2
    #: Scale of the behaviour-cloning term (the "bc reward"), before ``beta``.
    bc_weight: float = 50.0
    #: Lower end of the regularisation weight ``beta`` sampled in training, ``U(min, 1)``.
    reg_weight_min: float = 0.2
    #: Train each transition with a preference near its behaviour preference. Fixed by the
    #: method name (``prmorl_nofilter``: off).
    filter_prefs: bool = True
    #: With filtering: how far (fraction of the angle) the training preference is turned
    #: from the behaviour preference towards a uniformly random preference.
    pref_rotation: float = 0.0
    #: Adapt ``beta`` per target preference at deployment. Fixed by the method name
    #: (``prmorl_noadapt``: off).
    adapt_weight: bool = True
    #: Deployment rounds of episodes that drive the adaptation, before the measured one.
    adapt_rounds: int = 3
    #: Gradient steps on the weight's distribution after each round, and their Adam rate.
    adapt_updates: int = 20
    adapt_lr: float = 0.01

    def check(self) -> None:
        super().check()
        if not 0 <= self.gamma < 1:
            raise ConfigKeyError("gamma", f"config gamma must be in [0, 1), got {self.gamma}")
        if not 0 < self.tau <= 1:
            raise ConfigKeyError("tau", f"config tau must be in (0, 1], got {self.tau}")
        if not 0 <= self.reg_weight_min < 1:
            raise ConfigKeyError("reg_weight_min",
                                 f"config reg_weight_min must be in [0, 1), "
                                 f"got {self.reg_weight_min}")
        if not 0 <= self.pref_rotation <= 1:
            raise ConfigKeyError("pref_rotation",
                                 f"config pref_rotation must be in [0, 1], "
                                 f"got {self.pref_rotation}")
        for name in ("policy_freq", "adapt_updates"):
            if getattr(self, name) < 1:
                raise ConfigKeyError(name, f"config {name} must be >= 1, got {getattr(self, name)}")
        if self.adapt_rounds < 0:
            raise ConfigKeyError("adapt_rounds",
                                 f"config adapt_rounds must be >= 0, got {self.adapt_rounds}")
        if self.bc_weight <= 0:
            raise ConfigKeyError("bc_weight", f"config bc_weight must be > 0, got {self.bc_weight}")
        for name in ("policy_noise", "noise_clip"):
            if getattr(self, name) < 0:
                raise ConfigKeyError(name, f"config {name} must be >= 0, got {getattr(self, name)}")


# --- 1. behaviour-preference filtering ---------------------------------------------------
def behaviour_preferences(returns: torch.Tensor) -> torch.Tensor:
    """The behaviour preference of each trajectory: its return vector (non-negative, here
    the sum of min-max normalised rewards) divided by its L1 norm; a zero return gives
    the uniform preference."""
    r = returns.clamp(min=0.0)
    total = r.sum(-1, keepdim=True)
    uniform = torch.full_like(r, 1.0 / r.shape[-1])
    return torch.where(total > 0, r / total.clamp(min=1e-12), uniform)


def random_preferences(n: int, n_obj: int, gen: torch.Generator) -> torch.Tensor:
    """``n`` preferences uniform on the simplex (normalised exponentials, Dirichlet(1))."""
    e = -torch.log(torch.rand(n, n_obj, generator=gen).clamp(min=1e-12))
    return e / e.sum(-1, keepdim=True)


def rotate_towards(w_from: torch.Tensor, w_to: torch.Tensor, fraction: float) -> torch.Tensor:
    """The preference ``fraction`` of the angle from ``w_from`` towards ``w_to`` on the
    great circle through them (directions, so the result is L1-normalised). Both are in
    the non-negative orthant, so every point of the arc is too."""
    if fraction <= 0:
        return w_from / w_from.sum(-1, keepdim=True)
    if fraction >= 1:
        return w_to / w_to.sum(-1, keepdim=True)
    u = w_from / w_from.norm(dim=-1, keepdim=True)
    v = w_to / w_to.norm(dim=-1, keepdim=True)
    cos = (u * v).sum(-1, keepdim=True).clamp(-1.0, 1.0)
    angle = torch.arccos(cos)
    # The component of v orthogonal to u; where u and v coincide there is nothing to turn.
    ortho = v - cos * u
    ortho_norm = ortho.norm(dim=-1, keepdim=True)
    ortho = torch.where(ortho_norm > 1e-9, ortho / ortho_norm.clamp(min=1e-12),
                        torch.zeros_like(ortho))
    turned = torch.cos(fraction * angle) * u + torch.sin(fraction * angle) * ortho
    turned = turned.clamp(min=0.0)
    return turned / turned.sum(-1, keepdim=True)


def training_preferences(behaviour: torch.Tensor, cfg: PRMORLConfig,
                         gen: torch.Generator) -> torch.Tensor:
    """The preference each sampled transition is trained with (module docstring, 1)."""
    w_rand = random_preferences(behaviour.shape[0], behaviour.shape[1], gen).to(behaviour)
    if not cfg.filter_prefs:
        return w_rand
    return rotate_towards(behaviour, w_rand, cfg.pref_rotation)


# --- networks --------------------------------------------------------------------------
def cond_dim(obs_dim: int, n_obj: int) -> int:
    """Width of ``[s, w, beta]``."""
    return obs_dim + n_obj + 1


class Actor(nn.Module):
    def __init__(self, cfg: PRMORLConfig, obs_dim: int, n_obj: int, act_dim: int):
        super().__init__()
        self.body = mlp(cond_dim(obs_dim, n_obj), act_dim, cfg.hidden, cfg.n_layer,
                        cfg.dropout, tanh_out=True)

    def forward(self, x):
        return self.body(x)


class VectorQ(nn.Module):
    """``Q(s, w, beta, a)``: one output per objective."""

    def __init__(self, cfg: PRMORLConfig, obs_dim: int, n_obj: int, act_dim: int):
        super().__init__()
        self.body = mlp(cond_dim(obs_dim, n_obj) + act_dim, n_obj, cfg.hidden, cfg.n_layer, 0.0)

    def forward(self, x, a):
        return self.body(torch.cat([x, a], dim=-1))


# --- 3. the regularised actor loss -------------------------------------------------------
def actor_loss(q: torch.Tensor, w: torch.Tensor, beta: torch.Tensor, pi: torch.Tensor,
               a: torch.Tensor, bc_weight: float) -> torch.Tensor:
    """Module docstring, 3: ``q`` (B, n_obj) the critic at the policy's action, ``beta``
    (B, 1), ``pi``/``a`` the policy's and the data's actions in [-1, 1]."""
    wq = (w * q).sum(-1)
    scale = 1.0 / wq.abs().mean().detach().clamp(min=1e-8)
    bc = ((pi - a) ** 2).mean(-1)
    b = beta.squeeze(-1)
    return ((1 - b) * (-scale * wq) + b * bc_weight * bc).mean()


def squash_weight(x: torch.Tensor, reg_weight_min: float) -> torch.Tensor:
    """Pre-squash value -> regularisation weight in ``[reg_weight_min, 1]``."""
    return reg_weight_min + (1 - reg_weight_min) * 0.5 * (torch.tanh(x) + 1)


def prmorl_actor(cfg: PRMORLConfig, obs_dim: int, act_dim: int, n_obj: int) -> Actor:
    """The actor of PRMORL, as the learner trains it and the policy loads it."""
    return Actor(cfg, obs_dim, n_obj, act_dim)


class PRMORLLearner(Learner):
    def build(self) -> nn.ModuleDict:
        d, c = self.data, self.cfg
        dims = (d.obs_dim, d.n_obj, d.act_dim)
        nets = nn.ModuleDict({"actor": prmorl_actor(c, d.obs_dim, d.act_dim, d.n_obj),
                              "q1": VectorQ(c, *dims), "q2": VectorQ(c, *dims)})
        for src in ("actor", "q1", "q2"):
            nets[f"{src}_t"] = type(nets[src])(c, *dims)
            nets[f"{src}_t"].load_state_dict(nets[src].state_dict())
            nets[f"{src}_t"].requires_grad_(False)
        # rtg at a trajectory's first step is its whole (normalised) return.
        self.behaviour = behaviour_preferences(d.rtg[d.start])
        return nets

    def build_optimizers(self) -> str:
        n, c = self.nets, self.cfg
        self.opts["actor"], kind = make_adamw(n["actor"].parameters(), c.lr, c.weight_decay,
                                              self.device)
        self.opts["critic"], _ = make_adamw(list(n["q1"].parameters()) + list(n["q2"].parameters()),
                                            c.critic_lr, c.weight_decay, self.device)
        return kind

    def sample(self, gen: torch.Generator) -> dict:
        d, c = self.data, self.cfg
        i = d.random_steps(c.batch_size, gen)
        w = training_preferences(self.behaviour[i].cpu(), c, gen).to(self.device)
        beta = c.reg_weight_min + (1 - c.reg_weight_min) * torch.rand(
            c.batch_size, 1, generator=gen).to(self.device)
        noise = (torch.randn(c.batch_size, d.act_dim, generator=gen).to(self.device)
                 * c.policy_noise).clamp(-c.noise_clip, c.noise_clip)
        return {"x": torch.cat([d.obs[i], w, beta], -1), "x2": torch.cat([d.next_obs[i], w, beta], -1),
                "w": w, "beta": beta, "a": d.act[i], "r": d.rew[i], "done": d.done[i],
                "noise": noise}

    def update(self, b: dict) -> dict:
        n, c = self.nets, self.cfg
        with self.autocast():
            with torch.no_grad():
                a2 = (n["actor_t"](b["x2"]).float() + b["noise"]).clamp(-1.0, 1.0)
                t1, t2 = n["q1_t"](b["x2"], a2).float(), n["q2_t"](b["x2"], a2).float()
                pick_first = ((b["w"] * t1).sum(-1) <= (b["w"] * t2).sum(-1)).unsqueeze(-1)
                q_next = torch.where(pick_first, t1, t2)
                y = b["r"] + c.gamma * (1 - b["done"]).unsqueeze(-1) * q_next
            critic_loss = (((n["q1"](b["x"], b["a"]).float() - y) ** 2).mean()
                           + ((n["q2"](b["x"], b["a"]).float() - y) ** 2).mean())
        self._step("critic", critic_loss, list(n["q1"].parameters()) + list(n["q2"].parameters()))
        out = {"loss": critic_loss.detach(), "lr": c.lr}
        if self.step % c.policy_freq == 0:
            with self.autocast():
                pi = n["actor"](b["x"]).float()
                q = n["q1"](b["x"], pi).float()
                loss_pi = actor_loss(q, b["w"], b["beta"], pi, b["a"], c.bc_weight)
            self._step("actor", loss_pi, list(n["actor"].parameters()))
            self.after_actor_step()
            # The actor loss reached the critic's parameters too; those gradients are not used.
            for p in n["q1"].parameters():
                p.grad = None
            with torch.no_grad():
                for src in ("actor", "q1", "q2"):
                    torch._foreach_lerp_(list(n[f"{src}_t"].parameters()),
                                         list(n[src].parameters()), c.tau)
            self.last_actor_loss = loss_pi.detach()
        out["actor_loss"] = getattr(self, "last_actor_loss", torch.tensor(float("nan")))
        self.step += 1
        return out

    def _step(self, name: str, loss: torch.Tensor, params: list) -> None:
        opt = self.opts[name]
        opt.zero_grad(set_to_none=True)
        loss.backward()
        if self.cfg.grad_clip > 0:
            torch.nn.utils.clip_grad_norm_(params, self.cfg.grad_clip, foreach=True)
        opt.step()


# --- 4. regularisation weight adaptation -------------------------------------------------
def adapt_step(mean: float, log_std: float, x: np.ndarray, scores: np.ndarray,
               updates: int, lr: float) -> tuple[float, float]:
    """One round of the deployment search over the pre-squash regularisation weight.

    ``x`` are the values the round's episodes used, drawn from ``N(mean, exp(log_std))``,
    ``scores`` their scalarised returns ``w . G``. ``updates`` Adam steps of rate ``lr``
    ascend the importance-weighted surrogate ``sum_i p(x_i) / p_old(x_i) * (score_i -
    mean score)``; the log standard deviation stays in :data:`ADAPT_LOG_STD_RANGE`. Returns
    the new ``(mean, log_std)``."""
    x = torch.as_tensor(np.asarray(x, np.float64))
    adv = torch.as_tensor(np.asarray(scores, np.float64))
    adv = adv - adv.mean()
    m = torch.tensor(float(mean), dtype=torch.float64, requires_grad=True)
    s = torch.tensor(float(log_std), dtype=torch.float64, requires_grad=True)

    def log_density(mu, ls):
        return -0.5 * ((x - mu) / ls.exp()) ** 2 - ls

    old = log_density(m, s).detach()
    opt = torch.optim.Adam([m, s], lr=lr)
    for _ in range(updates):
        ratio = torch.exp(log_density(m, s) - old)
        loss = -(ratio * adv).sum()
        opt.zero_grad()
        loss.backward()
        opt.step()
        with torch.no_grad():
            s.clamp_(*ADAPT_LOG_STD_RANGE)
    return m.item(), s.item()


class PRMORLPolicy(Policy):
    conditions_on_return = False
    config_cls = PRMORLConfig

    def __init__(self, meta: dict, tensors: dict, device="cpu"):
        super().__init__(meta, tensors, device)
        #: Per target preference (its rounded row as a key): the search's ``[mean, log_std]``.
        self.weight_search: dict[tuple, list] = {}
        #: Rounds reported through :meth:`observe_returns`; after ``adaptation_rounds`` of
        #: them every reset acts with the searched means.
        self.rounds_seen = 0
        # A fixed stream: the same artifact adapts the same way on every run.
        self._draws = torch.Generator().manual_seed(0)
        self.beta = None

    def build_net(self) -> nn.Module:
        return prmorl_actor(self.cfg, self.obs_dim, self.act_dim, self.n_obj)

    @property
    def adaptation_rounds(self) -> int:
        """Rounds of deployment episodes the evaluator runs (and reports back through
        :meth:`observe_returns`) before the measured one."""
        return int(self.cfg.adapt_rounds) if self.cfg.adapt_weight else 0

    def _keys(self, w: np.ndarray) -> list:
        return [tuple(float(v) for v in np.round(row.astype(np.float64), 6)) for row in w]

    def _reset_context(self, B: int) -> None:
        keys = self._keys(self.w.cpu().numpy())
        searching = self.rounds_seen < self.adaptation_rounds
        x = np.empty(B)
        for k, key in enumerate(keys):
            mean, log_std = self.weight_search.setdefault(key, [0.0, 0.0])
            if searching:
                x[k] = mean + math.exp(log_std) * float(torch.randn((), generator=self._draws))
            else:
                x[k] = mean
        self._keys_now, self._x_now = keys, x
        self.beta = squash_weight(torch.as_tensor(x, dtype=torch.float32),
                                  self.cfg.reg_weight_min).unsqueeze(-1).to(self.device)

    def observe_returns(self, returns) -> None:
        """The raw return vectors (B, n_obj) of the episodes started by the last
        :meth:`reset`: each preference's search takes one :func:`adapt_step` on the
        scalarised normalised returns of its episodes."""
        G = self._check("returns", returns, self.n_obj, len(self._keys_now))
        scores = (self.w * self.norm.target(G)).sum(-1).cpu().numpy()
        rows: dict[tuple, list] = {}
        for k, key in enumerate(self._keys_now):
            rows.setdefault(key, []).append(k)
        for key, idx in rows.items():
            mean, log_std = self.weight_search[key]
            self.weight_search[key] = list(adapt_step(mean, log_std, self._x_now[idx],
                                                      scores[idx], self.cfg.adapt_updates,
                                                      self.cfg.adapt_lr))
        self.rounds_seen += 1

    def _act(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(torch.cat([obs, self.w, self.beta], dim=-1))


register("prmorl", "PRMORL", PRMORLConfig, PRMORLLearner, PRMORLPolicy,
         "TD3+BC on [s, w, beta], behaviour-preference filtering, deployment weight adaptation",
         use_pref=True, filter_prefs=True, adapt_weight=True)
register("prmorl_nofilter", "PRMORL w/o filtering", PRMORLConfig, PRMORLLearner, PRMORLPolicy,
         "PRMORL training every transition with uniformly random preferences",
         use_pref=True, filter_prefs=False, adapt_weight=True)
register("prmorl_noadapt", "PRMORL w/o adaptation", PRMORLConfig, PRMORLLearner, PRMORLPolicy,
         "PRMORL acting with a fixed regularisation weight", use_pref=True, filter_prefs=True,
         adapt_weight=False)
