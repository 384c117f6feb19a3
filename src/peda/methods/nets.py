"""Network building blocks: the ReLU MLP of the BC / RvS / CQL families and the GPT-2 style
causal transformer block of MODT (paper Appendix E; docs/methods.md "Architectures and settings")."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

#: Activations of the transformer block's MLP (``DTConfig.activation``): ReLU as the
#: authors' GPT-2 configuration, or GPT-2's own GELU.
ACTIVATIONS = {"relu": nn.ReLU, "gelu": nn.GELU}
#: Weight initialisations of :func:`mlp`: ``torch`` (PyTorch's default), or the authors' RvS
#: scheme (orthogonal hidden layers, gain sqrt 2, zero biases; output layer PyTorch's default).
INITS = ("torch", "orthogonal")


def mlp(in_dim: int, out_dim: int, hidden: int, n_layer: int, dropout: float = 0.0,
        tanh_out: bool = False, init: str = "torch") -> nn.Sequential:
    """``n_layer`` hidden layers of ``hidden`` ReLU units (dropout after each), a linear
    output, optionally ``tanh`` (deterministic policies: actions in [-1, 1]). ``init`` is
    one of :data:`INITS`."""
    if init not in INITS:
        raise ValueError(f"unknown init {init!r}; expected one of {', '.join(INITS)}")
    layers, d = [], in_dim
    for _ in range(n_layer):
        linear = nn.Linear(d, hidden)
        if init == "orthogonal":
            nn.init.orthogonal_(linear.weight, gain=math.sqrt(2))
            nn.init.zeros_(linear.bias)
        layers += [linear, nn.ReLU()]
        if dropout > 0:
            layers.append(nn.Dropout(dropout))
        d = hidden
    layers.append(nn.Linear(d, out_dim))
    if tanh_out:
        layers.append(nn.Tanh())
    return nn.Sequential(*layers)


class CausalSelfAttention(nn.Module):
    def __init__(self, hidden: int, n_head: int, dropout: float):
        super().__init__()
        if hidden % n_head:
            raise ValueError(f"hidden {hidden} is not divisible by n_head {n_head}")
        self.n_head, self.dropout = n_head, dropout
        self.qkv = nn.Linear(hidden, 3 * hidden)
        self.proj = nn.Linear(hidden, hidden)
        self.resid_drop = nn.Dropout(dropout)

    def forward(self, x: torch.Tensor, queries: slice | None = None) -> torch.Tensor:
        """Causal self-attention (B, L, H) -> (B, L, H); with ``queries`` (a slice of the L
        positions) the outputs at those positions only, each still seeing every key up to
        its own position."""
        B, L, H = x.shape
        q, k, v = self.qkv(x).view(B, L, 3, self.n_head, H // self.n_head).permute(2, 0, 3, 1, 4)
        mask = None
        if queries is not None:
            q, pos = q[:, :, queries], torch.arange(L, device=x.device)
            if list(range(L)[queries]) != [L - 1]:  # the last position alone sees every key
                mask = pos[None] <= pos[queries][:, None]
            L = q.shape[2]
        y = F.scaled_dot_product_attention(q, k, v, attn_mask=mask, is_causal=queries is None,
                                           dropout_p=self.dropout if self.training else 0.0)
        return self.resid_drop(self.proj(y.transpose(1, 2).reshape(B, L, H)))


class Block(nn.Module):
    """GPT-2 block: pre-LayerNorm attention and MLP (``n_inner`` units, ``activation`` one of
    :data:`ACTIVATIONS`), residuals."""

    def __init__(self, hidden: int, n_head: int, n_inner: int, dropout: float,
                 activation: str = "relu"):
        super().__init__()
        if activation not in ACTIVATIONS:
            raise ValueError(f"unknown activation {activation!r}; expected one of "
                             f"{', '.join(ACTIVATIONS)}")
        self.ln1 = nn.LayerNorm(hidden)
        self.attn = CausalSelfAttention(hidden, n_head, dropout)
        self.ln2 = nn.LayerNorm(hidden)
        self.mlp = nn.Sequential(nn.Linear(hidden, n_inner), ACTIVATIONS[activation](),
                                 nn.Linear(n_inner, hidden), nn.Dropout(dropout))

    def forward(self, x: torch.Tensor, queries: slice | None = None) -> torch.Tensor:
        """(B, L, H) -> (B, L, H), or with ``queries`` the outputs at those positions only
        (:meth:`CausalSelfAttention.forward`): where only some tokens' outputs are read, the
        attention's projection and the MLP run for those alone."""
        if queries is None:
            x = x + self.attn(self.ln1(x))
        else:
            x = x[:, queries] + self.attn(self.ln1(x), queries)
        return x + self.mlp(self.ln2(x))


def action_mse(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean squared action error over the batch and action dims (the last two): a scalar
    for ``(B, act)``, one loss per seed for seed-stacked ``(S, B, act)`` (peda.training.seeds)."""
    return ((pred.float() - target) ** 2).mean(dim=(-2, -1))


class StackedMLP(nn.Module):
    """``S`` copies of one :func:`mlp` (each with its own weights) run as one: inputs
    ``(S, B, in)``, every linear layer one batched matmul (``baddbmm``). It lets the trainer
    train the seeds of a job together (docs/methods.md "Trainer"); dropout masks are drawn
    for all seeds at once from torch's global generator."""

    def __init__(self, nets: list[nn.Sequential]):
        super().__init__()
        self.kinds: list = []
        self.weight, self.bias = nn.ParameterList(), nn.ParameterList()
        for i, m in enumerate(nets[0]):
            if isinstance(m, nn.Linear):
                self.weight.append(nn.Parameter(torch.stack(
                    [n[i].weight.detach().t() for n in nets]).contiguous()))
                self.bias.append(nn.Parameter(torch.stack(
                    [n[i].bias.detach()[None] for n in nets]).contiguous()))
                self.kinds.append(("linear", i, len(self.weight) - 1))
            elif isinstance(m, (nn.ReLU, nn.Tanh)):
                self.kinds.append((type(m).__name__.lower(), i, None))
            elif isinstance(m, nn.Dropout):
                self.kinds.append(("dropout", i, m.p))
            else:
                raise TypeError(f"cannot stack layer {type(m).__name__}")

    @staticmethod
    def supports(net: nn.Module) -> bool:
        return isinstance(net, nn.Sequential) and all(
            isinstance(m, (nn.Linear, nn.ReLU, nn.Tanh, nn.Dropout)) for m in net)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        for kind, _, arg in self.kinds:
            if kind == "linear":
                x = torch.baddbmm(self.bias[arg], x, self.weight[arg])
            elif kind == "relu":
                x = torch.relu(x)
            elif kind == "tanh":
                x = torch.tanh(x)
            else:
                x = F.dropout(x, arg, self.training)
        return x

    def seed_state(self, s: int, state: dict | None = None) -> dict:
        """Seed ``s``'s weights as the state dict of the :func:`mlp` they came from, read
        from ``state`` (a state dict of this module, e.g. a weight average) or the live one."""
        state = self.state_dict() if state is None else state
        out = {}
        for kind, i, arg in self.kinds:
            if kind == "linear":
                out[f"{i}.weight"] = state[f"weight.{arg}"][s].detach().t().contiguous().clone()
                out[f"{i}.bias"] = state[f"bias.{arg}"][s, 0].detach().clone()
        return out
