"""AdamW on torch's fused kernel, without ``torch.optim``'s start-up cost.

Appendix E: AdamW (lr 1e-4, weight decay 1e-3). The fused kernel (``aten::_fused_adamw_``,
on CPU since torch 2.4) is what ``torch.optim.AdamW(fused=True)`` calls; a 3 x 512 MLP
step takes ~5 ms with it against ~13 ms with the default implementation (measured here).
We call it directly because constructing any ``torch.optim`` optimiser imports
``torch._dynamo``, 1-2 s per process on this machine, paid by each of the default
workflow's 288 short training runs. The update is the same kernel with the same
arguments, so the weights equal ``torch.optim.AdamW(fused=True)``'s bit for bit
(tests/test_methods.py checks it). Where the kernel is missing or fails on the device,
:func:`make_adamw` falls back to ``torch.optim.AdamW`` (foreach).
"""

from __future__ import annotations

import torch


class FusedAdamW:
    """Minimal AdamW: ``zero_grad``, ``step``, ``lr`` (settable), ``state_dict``."""

    kind = "fused"

    def __init__(self, params, lr: float, weight_decay: float, betas=(0.9, 0.999),
                 eps: float = 1e-8):
        self.params = [p for p in params if p.requires_grad]
        self.lr, self.weight_decay, self.betas, self.eps = float(lr), float(weight_decay), betas, eps
        self.exp_avg = [torch.zeros_like(p, memory_format=torch.preserve_format) for p in self.params]
        self.exp_avg_sq = [torch.zeros_like(p, memory_format=torch.preserve_format)
                           for p in self.params]
        self.steps = [torch.zeros((), dtype=torch.float32, device=p.device) for p in self.params]

    def zero_grad(self, set_to_none: bool = True) -> None:
        for p in self.params:
            p.grad = None

    @torch.no_grad()
    def step(self) -> None:
        idx = [i for i, p in enumerate(self.params) if p.grad is not None]
        if not idx:
            return
        ps = [self.params[i] for i in idx]
        steps = [self.steps[i] for i in idx]
        torch._foreach_add_(steps, 1)
        torch._fused_adamw_(ps, [p.grad for p in ps], [self.exp_avg[i] for i in idx],
                            [self.exp_avg_sq[i] for i in idx], [], steps, lr=self.lr,
                            beta1=self.betas[0], beta2=self.betas[1],
                            weight_decay=self.weight_decay, eps=self.eps, amsgrad=False,
                            maximize=False)

    def state_dict(self) -> dict:
        return {"exp_avg": list(self.exp_avg), "exp_avg_sq": list(self.exp_avg_sq),
                "steps": list(self.steps), "lr": self.lr}

    @torch.no_grad()
    def load_state_dict(self, sd: dict) -> None:
        for name in ("exp_avg", "exp_avg_sq", "steps"):
            mine, theirs = getattr(self, name), sd[name]
            if len(mine) != len(theirs):
                raise ValueError(f"optimiser state has {len(theirs)} {name} tensors, expected "
                                 f"{len(mine)}")
            for a, b in zip(mine, theirs):
                a.copy_(b)
        self.lr = float(sd["lr"])


class TorchAdamW:
    """The fallback: ``torch.optim.AdamW`` behind the same interface."""

    kind = "foreach"

    def __init__(self, params, lr: float, weight_decay: float):
        self.opt = torch.optim.AdamW(list(params), lr=lr, weight_decay=weight_decay, foreach=True)

    @property
    def lr(self) -> float:
        return self.opt.param_groups[0]["lr"]

    @lr.setter
    def lr(self, value: float) -> None:
        for g in self.opt.param_groups:
            g["lr"] = float(value)

    def zero_grad(self, set_to_none: bool = True) -> None:
        self.opt.zero_grad(set_to_none=True)

    def step(self) -> None:
        self.opt.step()

    def state_dict(self) -> dict:
        return self.opt.state_dict()

    def load_state_dict(self, sd: dict) -> None:
        self.opt.load_state_dict(sd)


def _fused_works(device: torch.device) -> bool:
    if not hasattr(torch, "_fused_adamw_"):
        return False
    try:
        p = torch.zeros(2, device=device, requires_grad=True)
        p.grad = torch.ones(2, device=device)
        opt = FusedAdamW([p], 1e-3, 0.0)
        opt.step()
        return bool(torch.isfinite(p).all())
    except (RuntimeError, NotImplementedError, TypeError):
        return False


_FUSED_OK: dict[str, bool] = {}


def make_adamw(params, lr: float, weight_decay: float, device) -> tuple:
    """AdamW for ``params``: the fused kernel where it works on ``device``, else torch's
    foreach AdamW. Returns ``(optimizer, kind)``."""
    device = torch.device(device)
    key = device.type
    if key not in _FUSED_OK:
        _FUSED_OK[key] = _fused_works(device)
    if _FUSED_OK[key]:
        return FusedAdamW(params, lr, weight_decay), "fused"
    return TorchAdamW(params, lr, weight_decay), "foreach"
