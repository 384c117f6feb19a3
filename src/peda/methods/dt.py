"""MODT(P) and MODT: the Decision Transformer with vector returns (paper section 5;
Appendix E; docs/methods.md "Architectures and settings").

Tokens per step, in order ``(g*, s*, a*)``, each embedded by one linear layer plus a learned
timestep embedding (500 entries; no positional embedding), LayerNorm after embedding,
GPT-2 blocks (1 head, ``n_inner`` 2048 at width 512, ReLU as the authors' configuration,
``activation``), the action predicted from the state
token by a linear layer and tanh. ``g = w * g_t`` is the preference-weighted full-episode
vector RTG. MODT(P) concatenates ``w`` to every token's input before embedding (the
paper's "Case 4", Appendix E): ``s* = s + w``, ``a* = a + w``, ``g* = g + w``; MODT sees
no ``w`` except through ``g``. ``modt_p_1d`` and ``modt_1d`` feed the 1-dim ``g = w . g_t``
instead (``scalar_rtg``; paper appendix "Training with 1-dim RTG").

Training windows are K = 20 consecutive steps starting at a uniformly drawn step, cut at
the episode end and padded on the right; with a causal mask and no positional embedding,
right padding never reaches a real token, so only the loss is masked. At test time the
context is the last ``eval_context`` steps (a parameter: the authors' code used 5 while
training on 20; docs/methods.md "Where we differ from the authors' code").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn

from peda.errors import ConfigKeyError
from peda.methods.base import BaseConfig, Learner, Policy, check_choice
from peda.methods.data import HORIZON, rtg_width, weighted_rtg
from peda.methods.nets import ACTIVATIONS, Block
from peda.methods.registry import register


@dataclass
class DTConfig(BaseConfig):
    warmup_steps: int = 10_000
    grad_clip: float = 0.25
    #: Training context K (steps; 3K tokens).
    context: int = 20
    #: Steps of context at test time (<= context).
    eval_context: int = 20
    n_head: int = 1
    n_inner: int = 2048
    #: Entries of the learned timestep embedding.
    max_timestep: int = HORIZON
    #: The blocks' MLP activation (peda.methods.nets.ACTIVATIONS): ReLU, the authors'
    #: setting (their GPT-2 config), or GPT-2's GELU.
    activation: str = "relu"
    #: Feed the 1-dim RTG ``w . g`` instead of the vector ``w * g`` (the ablation).
    scalar_rtg: bool = False
    #: Initialisation of the transformer blocks (:data:`DT_INITS`): ``torch`` (PyTorch's
    #: default), or GPT-2's as in the authors' GPT2Model (weights N(0, 0.02), residual
    #: projections N(0, 0.02 / sqrt(2 n_layer)), zero biases). The token embeddings and the
    #: action head keep PyTorch's default either way, as in the authors' code.
    init: str = "torch"
    #: Std of the timestep embedding's N(0, std) initialisation; 1.0 is PyTorch's default
    #: (the authors' code), whose entries then outweigh a state embedding's at the start.
    timestep_std: float = 1.0
    #: The return condition ``w * g`` is divided by this before it is embedded (1 = as is).
    #: The RTG is a sum of up to 500 min-max normalised rewards, so it is of order 10^2
    #: where the authors' raw returns / 1000 are of order 1; the horizon, 500, brings it
    #: back to [0, 1] (docs/methods.md "Where we differ from the authors' code").
    rtg_scale: float = 1.0
    #: Feed the average RTG over the steps left, ``w * g_t / (T_max - t)`` (MORvS's
    #: condition, :func:`peda.methods.rvs.rvs_input`), instead of the sum ``w * g_t``;
    #: ``rtg_scale`` divides it on top.
    rtg_average: bool = False

    def check(self) -> None:
        super().check()
        if self.context < 1:
            raise ConfigKeyError("context", f"config context must be >= 1, got {self.context}")
        if not 1 <= self.eval_context <= self.context:
            raise ConfigKeyError("eval_context",
                                 f"config eval_context must be in [1, context={self.context}], "
                                 f"got {self.eval_context}")
        for name in ("n_head", "n_inner"):
            if getattr(self, name) < 1:
                raise ConfigKeyError(name, f"config {name} must be >= 1, got {getattr(self, name)}")
        if self.hidden % self.n_head:
            raise ConfigKeyError("hidden",
                                 f"config hidden {self.hidden} is not divisible by n_head "
                                 f"{self.n_head}")
        if self.max_timestep < 1:
            raise ConfigKeyError("max_timestep",
                                 f"config max_timestep must be >= 1, got {self.max_timestep}")
        check_choice("activation", self.activation, tuple(ACTIVATIONS))
        check_choice("init", self.init, DT_INITS)
        if self.timestep_std <= 0:
            raise ConfigKeyError("timestep_std",
                                 f"config timestep_std must be > 0, got {self.timestep_std}")
        if self.rtg_scale <= 0:
            raise ConfigKeyError("rtg_scale", f"config rtg_scale must be > 0, got {self.rtg_scale}")


#: Initialisations of the transformer (``DTConfig.init``).
DT_INITS = ("torch", "gpt2")
#: GPT-2's weight std.
GPT2_STD = 0.02


def gpt2_init_(blocks: nn.ModuleList) -> None:
    """GPT-2's initialisation of ``blocks`` in place: every linear weight
    N(0, 0.02) and bias 0, the two projections that add into the residual stream (the
    attention output and the MLP's second layer) N(0, 0.02 / sqrt(2 n_layer))."""
    for m in blocks.modules():
        if isinstance(m, nn.Linear):
            nn.init.normal_(m.weight, 0.0, GPT2_STD)
            nn.init.zeros_(m.bias)
    resid_std = GPT2_STD / math.sqrt(2 * len(blocks))
    for blk in blocks:
        nn.init.normal_(blk.attn.proj.weight, 0.0, resid_std)
        nn.init.normal_(blk.mlp[2].weight, 0.0, resid_std)


class DecisionTransformer(nn.Module):
    def __init__(self, cfg: DTConfig, obs_dim: int, act_dim: int, n_obj: int):
        super().__init__()
        p = n_obj if cfg.use_pref else 0
        h = cfg.hidden
        self.embed_t = nn.Embedding(cfg.max_timestep, h)
        self.embed_g = nn.Linear(rtg_width(n_obj, cfg.scalar_rtg) + p, h)
        self.embed_s = nn.Linear(obs_dim + p, h)
        self.embed_a = nn.Linear(act_dim + p, h)
        self.embed_ln = nn.LayerNorm(h)
        self.drop = nn.Dropout(cfg.dropout)
        self.blocks = nn.ModuleList(Block(h, cfg.n_head, cfg.n_inner, cfg.dropout, cfg.activation)
                                    for _ in range(cfg.n_layer))
        self.ln_f = nn.LayerNorm(h)
        self.head = nn.Sequential(nn.Linear(h, act_dim), nn.Tanh())
        # Re-initialising draws from the global stream: only where asked, so the default
        # recipe's weights are those of the artifacts trained before these fields existed.
        if cfg.timestep_std != 1.0:
            nn.init.normal_(self.embed_t.weight, 0.0, cfg.timestep_std)
        if cfg.init == "gpt2":
            gpt2_init_(self.blocks)

    def embed(self, g, s, a, t) -> torch.Tensor:
        B, L = t.shape
        te = self.embed_t(t)
        x = torch.stack([self.embed_g(g) + te, self.embed_s(s) + te, self.embed_a(a) + te], dim=2)
        return self.drop(self.embed_ln(x.reshape(B, 3 * L, -1)))

    def forward(self, g, s, a, t) -> torch.Tensor:
        """``g, s, a`` (B, L, *) token inputs, ``t`` (B, L) timesteps -> actions (B, L, act)."""
        x = self.embed(g, s, a, t)
        for blk in self.blocks[:-1]:
            x = blk(x)
        # Actions are read at the state tokens (positions 1, 4, ...) only, so the last block
        # runs its projection and MLP for those: ~1/6 less work with 3 layers.
        x = self.blocks[-1](x, queries=slice(1, None, 3))
        return self.head(self.ln_f(x))

    def forward_last(self, g, s, a, t) -> torch.Tensor:
        """The action predicted at the last step only, (B, act): what acting needs. Equal
        to ``forward(...)[:, -1]``; it drops the last action token (the causal mask hides
        it from the state token) and runs the last block for the last state token only,
        about a third less work with 3 layers."""
        x = self.embed(g, s, a, t)[:, :-1]
        for blk in self.blocks[:-1]:
            x = blk(x)
        x = self.blocks[-1](x, queries=slice(-1, None))
        return self.head(self.ln_f(x[:, 0]))


def tokens(s, a, g, w, use_pref: bool, scalar_rtg: bool = False, rtg_scale: float = 1.0,
           steps_left: torch.Tensor | None = None):
    """Token inputs: ``g = w * rtg / rtg_scale`` (``w . rtg / rtg_scale`` with
    ``scalar_rtg``), the RTG first divided by ``steps_left`` where given (``rtg_average``);
    with ``use_pref`` w is appended to all three."""
    if steps_left is not None:
        g = g / steps_left.to(g.dtype)[..., None]
    g = weighted_rtg(g, w, scalar_rtg)
    if rtg_scale != 1.0:
        g = g / rtg_scale
    if use_pref:
        s, a, g = (torch.cat([x, w], dim=-1) for x in (s, a, g))
    return g, s, a


def dt_net(cfg: DTConfig, obs_dim: int, act_dim: int, n_obj: int) -> nn.Module:
    """The actor of MODT(P) / MODT, as the learner trains it and the policy loads it."""
    return DecisionTransformer(cfg, obs_dim, act_dim, n_obj)


class DTLearner(Learner):
    def build(self) -> nn.ModuleDict:
        d = self.data
        self.offsets = torch.arange(self.cfg.context, device=self.device)
        return nn.ModuleDict({"actor": dt_net(self.cfg, d.obs_dim, d.act_dim, d.n_obj)})

    def sample(self, gen: torch.Generator) -> dict:
        d = self.data
        first = d.random_steps(self.cfg.batch_size, gen)
        idx = first[:, None] + self.offsets
        end = d.end[first][:, None]
        mask = idx < end
        idx = torch.minimum(idx, end - 1)
        w = d.pref[first][:, None].expand(-1, idx.shape[1], -1)
        left = d.norm.horizon - d.t[idx] if self.cfg.rtg_average else None
        g, s, a = tokens(d.obs[idx], d.act[idx], d.rtg[idx], w, self.cfg.use_pref,
                         self.cfg.scalar_rtg, self.cfg.rtg_scale, left)
        t = d.t[idx].clamp(max=self.cfg.max_timestep - 1)
        return {"g": g, "s": s, "a_in": a, "t": t, "a": d.act[idx], "mask": mask}

    def loss(self, batch: dict) -> torch.Tensor:
        pred = self.nets["actor"](batch["g"], batch["s"], batch["a_in"], batch["t"]).float()
        m = batch["mask"].to(pred.dtype)[..., None]
        return ((pred - batch["a"]) ** 2 * m).sum() / (m.sum() * pred.shape[-1])


class DTPolicy(Policy):
    config_cls = DTConfig

    def build_net(self) -> nn.Module:
        self.eval_context = self.cfg.eval_context
        return dt_net(self.cfg, self.obs_dim, self.act_dim, self.n_obj)

    def _reset_context(self, B: int) -> None:
        p = self.n_obj if self.cfg.use_pref else 0
        K, dev = self.eval_context, self.device
        self.S = torch.zeros(B, K, self.obs_dim + p, device=dev)
        self.A = torch.zeros(B, K, self.act_dim + p, device=dev)
        self.G = torch.zeros(B, K, rtg_width(self.n_obj, self.cfg.scalar_rtg) + p, device=dev)
        self.T = torch.zeros(B, K, dtype=torch.int64, device=dev)

    def _act_rows(self, obs: torch.Tensor, rows: torch.Tensor | None) -> torch.Tensor:
        B = obs.shape[0]
        # The current step's action token is a placeholder: the state token that predicts
        # it cannot attend to it (causal mask).
        left = None
        if self.cfg.rtg_average:
            horizon = self.norm.horizon
            left = torch.full((B,), horizon - min(self.t, horizon - 1), device=self.device)
        g, s, a = tokens(obs, torch.zeros(B, self.act_dim, device=self.device), self.g, self.w,
                         self.cfg.use_pref, self.cfg.scalar_rtg, self.cfg.rtg_scale, left)
        roll = lambda buf, x: torch.cat([buf[:, 1:], x[:, None]], dim=1)  # noqa: E731
        self.S, self.A, self.G = roll(self.S, s), roll(self.A, a), roll(self.G, g)
        t = torch.full((B,), min(self.t, self.cfg.max_timestep - 1), dtype=torch.int64,
                       device=self.device)
        self.T = roll(self.T, t)
        n = min(self.t + 1, self.eval_context)
        context = (self.G[:, -n:], self.S[:, -n:], self.A[:, -n:], self.T[:, -n:])
        if rows is None:
            pred = self.net.forward_last(*context).float()
        else:
            # The transformer is most of an evaluation's work, and where a fall ends the
            # episode most rows are finished long before the horizon: run it on the rest.
            pred = torch.zeros(B, self.act_dim, device=self.device)
            if rows.numel():
                pred[rows] = self.net.forward_last(*(x[rows] for x in context)).float()
        a_tok = torch.cat([pred, self.w], dim=-1) if self.cfg.use_pref else pred
        self.A[:, -1] = a_tok
        return pred


# bf16_inference: acting is most of a transformer's evaluation job, and its forward pass
# under bf16 autocast is faster on a CPU that multiplies bf16 natively (AMX) without moving
# the hypervolumes beyond the seed-to-seed spread; on a CPU without it bf16 is emulated and
# much slower, which `--precision auto` avoids (docs/benchmarks.md "bf16 autocast").
register("modt_p", "MODT(P)", DTConfig, DTLearner, DTPolicy,
         "decision transformer, w concatenated to every token", use_pref=True,
         gpu=True, bf16_inference=True)
register("modt", "MODT", DTConfig, DTLearner, DTPolicy,
         "decision transformer, w only through the weighted RTG", use_pref=False,
         gpu=True, bf16_inference=True)
register("modt_p_1d", "MODT(P) 1-dim", DTConfig, DTLearner, DTPolicy,
         "MODT(P) fed the 1-dim RTG w . g", use_pref=True, scalar_rtg=True, gpu=True,
         bf16_inference=True)
register("modt_1d", "MODT 1-dim", DTConfig, DTLearner, DTPolicy,
         "MODT fed the 1-dim RTG w . g", use_pref=False, scalar_rtg=True, gpu=True,
         bf16_inference=True)
