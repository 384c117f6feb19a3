"""What every PEDA method shares: the config dataclass, typed ``--set`` overrides, the
optimiser, and the :class:`Learner` / :class:`Policy` base classes.

Shared hyperparameters are the paper's Appendix E table (docs/methods.md, "Architectures
and settings"): batch 64, hidden 512, 3 layers, dropout 0.1, ReLU, AdamW lr 1e-4,
weight decay 1e-3, MSE on actions (tanh output scaled to the action range). A family's
config subclass adds its own fields. The dataclass defaults are the paper's values, the
first of a job's three hyperparameter layers; a workflow config's ``method_params`` and
``method_env_params`` entries are the other two (:func:`peda.workflow.config.hyperparameter_layers`;
config/config.yaml holds the CPU sizes, config/paper.yaml the paper's steps per environment).
"""

from __future__ import annotations

import dataclasses
import math
import typing
from dataclasses import dataclass, fields
from typing import ClassVar

import numpy as np
import torch
from torch import nn

from peda.errors import ConfigKeyError
from peda.methods.data import REWARD_NORMS, STATE_NORMS

#: ``BaseConfig.lr_schedule``: the learning rate after the warm-up.
LR_SCHEDULES = ("constant", "cosine")

#: Config fields that only steer the trainer's bookkeeping; changing them does not
#: change the weights, so a checkpoint made with other values may still be resumed.
BOOKKEEPING_FIELDS = frozenset({"log_every", "checkpoint_every"})


@dataclass
class BaseConfig:
    """Fields every method has (Appendix E)."""

    steps: int = 200_000
    batch_size: int = 64
    hidden: int = 512
    n_layer: int = 3
    dropout: float = 0.1
    lr: float = 1e-4
    weight_decay: float = 1e-3
    #: Linear warm-up ``min((step+1)/warmup, 1)``; 0 = constant learning rate.
    warmup_steps: int = 0
    #: After the warm-up: ``constant`` (Appendix E) or ``cosine``, a half cosine from
    #: ``lr`` down to 0 at ``steps`` (:func:`lr_factor`).
    lr_schedule: str = "constant"
    #: Global gradient-norm clip; 0 = off.
    grad_clip: float = 0.0
    #: Decay of an exponential moving average of the actor's weights; the policy artifact
    #: stores the average instead of the last iterate. 0 = off (the paper). The decay at
    #: update t is ``min(ema, (1 + t) / (10 + t))`` (:func:`ema_decay`), so a k-step run's
    #: average is the same whatever the run's total length.
    ema: float = 0.0
    #: Whether the preference w is an input (the "(P)" variants). Fixed by the method name.
    use_pref: bool = True
    #: bf16 autocast for the forward pass (weights and optimiser stay float32).
    bf16: bool = False
    #: State statistics: the training data's ("data") or the behaviour ensemble's
    #: ("behavior", as the authors' code); peda.methods.data.STATE_NORMS.
    state_norm: str = STATE_NORMS[0]
    #: Rewards: per-objective min-max ("minmax") or raw / 1000 ("scale", the authors'
    #: released runs); peda.methods.data.REWARD_NORMS.
    reward_norm: str = REWARD_NORMS[0]
    log_every: int = 50
    #: Checkpoint every this many steps; 0 = five times per run.
    checkpoint_every: int = 0

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "BaseConfig":
        names = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in d.items() if k in names})

    def weights_dict(self) -> dict:
        """The fields that determine the weights (what a resumed run must match)."""
        return {k: v for k, v in self.to_dict().items() if k not in BOOKKEEPING_FIELDS}

    def check(self) -> None:
        """Reject values no run can use, naming the field: every float field finite, every
        learning rate in ``(0, LR_MAX]``, then each field's own range."""
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and not np.isfinite(value):
                raise ConfigKeyError(f.name, f"config {f.name} must be a finite number, "
                                             f"got {value}")
        for name in learning_rates(self):
            if not 0 < getattr(self, name) <= LR_MAX:
                raise ConfigKeyError(name, f"config {name} must be in (0, {LR_MAX:g}], "
                                           f"got {getattr(self, name)}")
        if not 0 <= self.weight_decay <= WEIGHT_DECAY_MAX:
            raise ConfigKeyError("weight_decay",
                                 f"config weight_decay must be in [0, {WEIGHT_DECAY_MAX:g}], "
                                 f"got {self.weight_decay}")
        for name in ("steps", "batch_size", "hidden", "n_layer"):
            if getattr(self, name) < 1:
                raise ConfigKeyError(name, f"config {name} must be >= 1, got {getattr(self, name)}")
        if not 0.0 <= self.dropout < 1.0:
            raise ConfigKeyError("dropout", f"config dropout must be in [0, 1), got {self.dropout}")
        if not 0.0 <= self.ema < 1.0:
            raise ConfigKeyError("ema", f"config ema must be in [0, 1), got {self.ema}")
        for name in ("warmup_steps", "grad_clip", "checkpoint_every"):
            if getattr(self, name) < 0:
                raise ConfigKeyError(name, f"config {name} must be >= 0, got {getattr(self, name)}")
        if self.log_every < 1:
            raise ConfigKeyError("log_every",
                                 f"config log_every must be >= 1, got {self.log_every}")
        check_choice("lr_schedule", self.lr_schedule, LR_SCHEDULES)
        check_choice("state_norm", self.state_norm, STATE_NORMS)
        check_choice("reward_norm", self.reward_norm, REWARD_NORMS)


#: Upper end of every learning rate (AdamW's step is about ``lr`` per weight, and the
#: weights are of order 1: a larger rate only diverges) and of the weight decay (AdamW
#: multiplies each weight by ``1 - lr * weight_decay`` per step, which must stay >= 0).
LR_MAX = 1.0
WEIGHT_DECAY_MAX = 1.0


def learning_rates(cfg: BaseConfig) -> list[str]:
    """The config's learning-rate fields: ``lr`` and every ``*_lr`` (a family's critics,
    temperature, adaptation)."""
    return [f.name for f in fields(cfg) if f.name == "lr" or f.name.endswith("_lr")]


def check_choice(name: str, value, allowed) -> None:
    """A config field that must be one of ``allowed``: a one-line error naming both."""
    if value not in allowed:
        raise ConfigKeyError(name,
                             f"config {name} must be one of {', '.join(map(str, allowed))}; "
                             f"got {value!r}")


# --- typed overrides -------------------------------------------------------------------
_TRUE = {"1", "true", "yes", "on"}
_FALSE = {"0", "false", "no", "off"}


def _parse_value(key: str, text, typ):
    if not isinstance(text, str):
        return _check_type(key, text, typ)
    origin = typing.get_origin(typ)
    if origin is typing.Union or str(origin) == "<class 'types.UnionType'>":
        args = [a for a in typing.get_args(typ) if a is not type(None)]
        if text.lower() in ("none", "null"):
            return None
        typ = args[0]
    try:
        if typ is bool:
            # Strict: the authors' parser read "False" as True (docs/methods.md).
            low = text.lower()
            if low in _TRUE:
                return True
            if low in _FALSE:
                return False
            raise ValueError
        if typ is int:
            return int(float(text)) if "e" in text.lower() and float(text).is_integer() else int(text)
        if typ is float:
            return float(text)
        if typ is str:
            return text
    except ValueError:
        raise ConfigKeyError(key,
                             f"config key {key!r}: cannot read {text!r} as "
                             f"{typ.__name__}") from None
    raise ConfigKeyError(key,
                         f"config key {key!r} of type {typ} cannot be set from the command line")


def _check_type(key: str, value, typ):
    """A value that arrives typed (a YAML config) must have the field's type."""
    origin = typing.get_origin(typ)
    if origin is typing.Union or str(origin) == "<class 'types.UnionType'>":
        if value is None:
            return None
        typ = next(a for a in typing.get_args(typ) if a is not type(None))
    ok = {bool: lambda v: isinstance(v, bool),
          int: lambda v: isinstance(v, int) and not isinstance(v, bool),
          float: lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)}.get(typ)
    if ok is not None and not ok(value):
        raise ConfigKeyError(key, f"config key {key!r} must be {typ.__name__}, got {value!r}")
    return float(value) if typ is float else value


def apply_overrides(cfg: BaseConfig, overrides, method: str = "", fixed: dict | None = None):
    """``cfg`` with ``overrides`` (``{"key": "value"}`` or ``["key=value", ...]``) applied,
    each value typed by the dataclass field. Unknown or fixed keys are one-line errors."""
    if overrides is None:
        return cfg
    if not isinstance(overrides, dict):
        pairs = {}
        for item in overrides:
            if "=" not in item:
                raise ValueError(f"--set expects key=value, got {item!r}")
            k, v = item.split("=", 1)
            pairs[k.strip()] = v.strip()
        overrides = pairs
    hints = typing.get_type_hints(type(cfg))
    valid = [f.name for f in fields(cfg)]
    changes = {}
    for key, value in overrides.items():
        if key not in valid:
            raise ConfigKeyError(key,
                                 f"unknown config key {key!r} for method "
                                 f"{method or type(cfg).__name__}; "
                                 f"valid keys: {', '.join(sorted(valid))}")
        if fixed and key in fixed:
            parsed = _parse_value(key, value, hints[key])
            if parsed != fixed[key]:
                raise ConfigKeyError(key,
                                     f"config key {key!r} is fixed to {fixed[key]!r} by method "
                                     f"{method!r}")
        changes[key] = _parse_value(key, value, hints[key])
    return dataclasses.replace(cfg, **changes)


# --- optimiser -------------------------------------------------------------------------
from peda.methods.optim import make_adamw  # noqa: E402  (re-exported for method modules)


def warmup_factor(step: int, warmup: int) -> float:
    """Appendix E's schedule ``min((step + 1) / warmup, 1)``; 1 without warm-up."""
    return 1.0 if warmup <= 0 else min((step + 1) / warmup, 1.0)


def lr_factor(step: int, cfg: "BaseConfig") -> float:
    """The learning rate at ``step`` as a fraction of ``cfg.lr``: the warm-up
    (:func:`warmup_factor`), then ``cfg.lr_schedule``."""
    f = warmup_factor(step, cfg.warmup_steps)
    if cfg.lr_schedule == "cosine" and step >= cfg.warmup_steps:
        span = max(cfg.steps - cfg.warmup_steps, 1)
        f *= 0.5 * (1.0 + math.cos(math.pi * min((step - cfg.warmup_steps) / span, 1.0)))
    return f


def ema_decay(step: int, decay: float) -> float:
    """The averaging weight of update ``step`` (0-based): ``decay``, lowered early in a run
    so the average is not dominated by the initial weights."""
    return min(decay, (1 + step) / (10 + step))


class WeightAverage:
    """An exponential moving average of a list of parameters (``BaseConfig.ema``), kept as
    tensors of the same shapes; ``update`` after every optimiser step."""

    def __init__(self, params, decay: float):
        self.params = list(params)
        self.decay = float(decay)
        self.avg = [p.detach().clone() for p in self.params]
        self.n = 0

    @torch.no_grad()
    def update(self) -> None:
        d = ema_decay(self.n, self.decay)
        torch._foreach_lerp_(self.avg, [p.detach() for p in self.params], 1.0 - d)
        self.n += 1

    def state_dict(self) -> dict:
        return {"avg": [a.clone() for a in self.avg], "n": self.n}

    def load_state_dict(self, sd: dict) -> None:
        for a, v in zip(self.avg, sd["avg"]):
            a.copy_(v)
        self.n = int(sd["n"])

    def averaged(self, module: nn.Module) -> dict:
        """``module``'s state dict with its averaged parameters in place of the live ones."""
        live = {id(p): a for p, a in zip(self.params, self.avg)}
        out = {}
        named = dict(module.named_parameters())
        for k, v in module.state_dict().items():
            p = named.get(k)
            out[k] = live[id(p)] if p is not None and id(p) in live else v
        return out


# --- learner ---------------------------------------------------------------------------
class Learner:
    """Owns a method's networks and optimisers during training.

    Subclasses implement :meth:`build` (returns an ``nn.ModuleDict`` with at least
    ``"actor"``, the network the policy artifact stores), :meth:`sample` (a batch of
    tensors from :class:`peda.methods.data.TrainData`, drawn with the given generator,
    vectorised) and either :meth:`loss` (supervised methods) or :meth:`update`.
    """

    #: Whether the trainer may train several seeds as one (peda.training.seeds.train_seeds): the
    #: supervised :meth:`update`, an ``"actor"`` that :class:`peda.methods.nets.StackedMLP`
    #: can stack, and a :meth:`loss` that reduces only the last two dims of the actor's
    #: output (so a seed-stacked batch gives one loss per seed).
    stackable: bool = False

    def __init__(self, cfg: BaseConfig, data, device: torch.device):
        self.cfg, self.data, self.device = cfg, data, torch.device(device)
        self.nets = self.build().to(self.device)
        self.opts = {}
        #: Updates done so far (drives the warm-up; part of the checkpoint).
        self.step = 0
        self.optimizer_kind = self.build_optimizers()
        #: The actor's weight average (``cfg.ema > 0``), what :meth:`export` stores.
        self.average = (WeightAverage(self.nets["actor"].parameters(), cfg.ema)
                        if cfg.ema > 0 else None)

    # subclasses -------------------------------------------------------------------
    def build(self) -> nn.ModuleDict:
        raise NotImplementedError

    def sample(self, gen: torch.Generator) -> dict:
        raise NotImplementedError

    def loss(self, batch: dict) -> torch.Tensor:
        raise NotImplementedError

    # defaults ---------------------------------------------------------------------
    def build_optimizers(self) -> str:
        opt, kind = make_adamw(self.nets.parameters(), self.cfg.lr, self.cfg.weight_decay,
                               self.device)
        self.opts["main"] = opt
        return kind

    def autocast(self):
        return torch.autocast(self.device.type, dtype=torch.bfloat16, enabled=self.cfg.bf16)

    def update(self, batch: dict) -> dict:
        """One supervised step; returns detached scalars to log."""
        opt = self.opts["main"]
        opt.lr = lr = self.cfg.lr * lr_factor(self.step, self.cfg)
        with self.autocast():
            loss = self.loss(batch)
        opt.zero_grad(set_to_none=True)
        # A seed-stacked learner's loss has one entry per seed (:class:`StackedLearner`);
        # summed, each seed's parameters get the gradient of their own loss.
        (loss.sum() if loss.dim() else loss).backward()
        if self.cfg.grad_clip > 0:
            self.clip_gradients(self.cfg.grad_clip)
        opt.step()
        self.after_actor_step()
        self.step += 1
        return {"loss": loss.detach(), "lr": lr}

    def clip_gradients(self, max_norm: float) -> None:
        """Scale the gradients so their global norm is at most ``max_norm``."""
        torch.nn.utils.clip_grad_norm_(self.nets.parameters(), max_norm, foreach=True)

    def after_actor_step(self) -> None:
        """Called after every optimiser step of the actor (a method with its own
        :meth:`update` calls it too): updates the weight average."""
        if self.average is not None:
            self.average.update()

    def train(self, mode: bool = True) -> None:
        self.nets.train(mode)

    def state_dict(self) -> dict:
        sd = {"nets": self.nets.state_dict(), "step": self.step,
              "opts": {k: o.state_dict() for k, o in self.opts.items()}}
        if self.average is not None:
            sd["average"] = self.average.state_dict()
        return sd

    def load_state_dict(self, sd: dict) -> None:
        self.nets.load_state_dict(sd["nets"])
        for k, o in self.opts.items():
            o.load_state_dict(sd["opts"][k])
        self.step = int(sd["step"])
        if self.average is not None:
            self.average.load_state_dict(sd["average"])

    def export(self) -> dict:
        """The inference weights (``model.safetensors``): the actor's state dict (its
        weight average where ``cfg.ema`` is on)."""
        actor = self.nets["actor"]
        sd = self.average.averaged(actor) if self.average is not None else actor.state_dict()
        return {k: v.detach().to("cpu").contiguous().clone() for k, v in sd.items()}


class StackedLearner(Learner):
    """The learners of several seeds as one: a :class:`~peda.methods.nets.StackedMLP`
    actor, one fused AdamW over its stacked tensors (elementwise, so each seed's update is
    its own) and the supervised step of :meth:`Learner.update`, with one loss per seed and a
    per-seed gradient-norm clip."""

    def __init__(self, learners: list):
        # Not Learner.__init__: the seeds' networks exist already and are stacked here.
        from peda.methods.nets import StackedMLP

        host = learners[0]
        self.cfg, self.data, self.device, self.n = host.cfg, host.data, host.device, len(learners)
        self.actor = StackedMLP([lr.nets["actor"] for lr in learners]).to(self.device)
        # The first learner hosts the stacked actor: its sample() and loss() are the method's.
        host.nets = self.nets = nn.ModuleDict({"actor": self.actor})
        self.host = host
        self.opt, self.optimizer_kind = make_adamw(self.actor.parameters(), self.cfg.lr,
                                                   self.cfg.weight_decay, self.device)
        self.opts = {"main": self.opt}
        # Elementwise, like the optimiser: each seed's average is its own.
        self.average = (WeightAverage(self.actor.parameters(), self.cfg.ema)
                        if self.cfg.ema > 0 else None)
        self.step = 0

    def sample(self, gens: list) -> dict:
        batches = [self.host.sample(g) for g in gens]
        return {k: torch.stack([b[k] for b in batches]) for k in batches[0]}

    def loss(self, batch: dict):
        return self.host.loss(batch)

    def autocast(self):
        return self.host.autocast()

    def clip_gradients(self, max_norm: float) -> None:
        """Each seed's gradients to a global norm of at most ``max_norm``, its own."""
        grads = [p.grad for p in self.actor.parameters()]
        norm = torch.stack([g.pow(2).reshape(self.n, -1).sum(1) for g in grads]).sum(0).sqrt()
        coef = (max_norm / (norm + 1e-6)).clamp(max=1.0)
        for g in grads:
            g.mul_(coef.view(-1, *([1] * (g.dim() - 1))))

    def seed_export(self, s: int) -> dict:
        """Seed ``s``'s inference weights (its weight average where ``cfg.ema`` is on)."""
        state = self.average.averaged(self.actor) if self.average is not None else None
        return self.actor.seed_state(s, state)

    def train(self, mode: bool = True) -> None:
        self.actor.train(mode)

    def state_dict(self) -> dict:
        sd = {"actor": self.actor.state_dict(), "opt": self.opt.state_dict(), "step": self.step}
        if self.average is not None:
            sd["average"] = self.average.state_dict()
        return sd

    def load_state_dict(self, sd: dict) -> None:
        self.actor.load_state_dict(sd["actor"])
        self.opt.load_state_dict(sd["opt"])
        self.step = int(sd["step"])
        if self.average is not None:
            self.average.load_state_dict(sd["average"])


# --- policy ----------------------------------------------------------------------------
class Policy:
    """The batched inference interface of every artifact (docs/architecture.md).

    ``reset(prefs (B, n_obj), targets (B, n_obj))`` starts B episodes with raw-unit initial
    targets; ``act(obs (B, obs_dim), last_rewards (B, n_obj)) -> actions (B, act_dim)``.
    ``act`` also takes ``live``, the mask of episodes still running (:meth:`_act_rows`).
    The target ``g`` is kept normalised (per-objective min-max of the training rewards)
    and decreased by the normalised reward received at every step (paper section 5,
    docs/methods.md "Normalisation"). Subclasses implement :meth:`build_net`,
    :meth:`_reset_context` and :meth:`_act` (tensors in, normalised actions out).
    """

    #: Whether the actions depend on the return targets given to :meth:`reset` (the
    #: return-conditioned families); the return-following table lists only these.
    conditions_on_return: ClassVar[bool] = True

    config_cls: type = BaseConfig

    def __init__(self, meta: dict, tensors: dict, device: str | torch.device = "cpu"):
        from peda.methods.data import Normaliser

        self.meta = meta
        self.env_id: str = meta["env_id"]
        self.method: str = meta["method"]
        dims = meta["dims"]
        self.obs_dim, self.act_dim, self.n_obj = int(dims["obs_dim"]), int(dims["act_dim"]), \
            int(dims["n_obj"])
        self.cfg = self.config_cls.from_dict(meta["config"])
        self.device = torch.device(device)
        self.norm = Normaliser.from_json(meta["normalisation"], self.device)
        self.net = self.build_net().to(self.device)
        try:
            self.net.load_state_dict({k: v.to(self.device) for k, v in tensors.items()})
        except RuntimeError as e:
            raise ValueError(f"policy weights do not fit {self.method}'s network: "
                             f"{str(e).splitlines()[0]}") from None
        self.net.eval()
        #: bf16 autocast at inference (default: as trained); settable after loading.
        self.bf16 = bool(self.cfg.bf16)
        self.rtg = None
        if meta.get("rtg"):
            from peda.rtg import RTGRegressor

            self.rtg = RTGRegressor.from_json(meta["rtg"], f"{self.method} policy.json 'rtg'")
        self.w = None
        self.g = None
        self.t = 0

    def build_net(self) -> nn.Module:
        raise NotImplementedError

    def autocast(self):
        return torch.autocast(self.device.type, dtype=torch.bfloat16, enabled=self.bf16)

    def _reset_context(self, B: int) -> None:
        pass

    def _act(self, obs: torch.Tensor) -> torch.Tensor:
        raise NotImplementedError

    def _act_rows(self, obs: torch.Tensor, rows: torch.Tensor | None) -> torch.Tensor:
        """Actions for the rows ``rows`` (the episodes still running; None: all). The others'
        actions are ignored, so a policy whose forward pass is expensive computes only these
        rows and returns anything finite for the rest (``dt.py``); by default every row."""
        return self._act(obs)

    def _check(self, name: str, a, dim: int, B: int | None = None) -> torch.Tensor:
        a = np.asarray(a, dtype=np.float32)
        if a.ndim != 2 or a.shape[1] != dim or (B is not None and a.shape[0] != B):
            want = f"({B if B is not None else 'B'}, {dim})"
            raise ValueError(f"{self.method}: {name} must have shape {want}, got {a.shape}")
        return torch.from_numpy(a).to(self.device)

    def reset(self, prefs, targets) -> None:
        w = self._check("prefs", prefs, self.n_obj)
        g = self._check("targets", targets, self.n_obj, w.shape[0])
        self.w = w
        self.g = self.norm.target(g)
        self.t = 0
        self._reset_context(w.shape[0])

    @torch.inference_mode()
    def act(self, obs, last_rewards, live=None) -> np.ndarray:
        """Actions for all B rows; ``live`` (B,) bool, optional: the episodes still running.
        The rows of finished episodes get some finite action, which the environment ignores
        (:meth:`_act_rows`)."""
        if self.w is None:
            raise RuntimeError(f"{self.method}: call reset() before act()")
        B = self.w.shape[0]
        o = self.norm.obs(self._check("obs", obs, self.obs_dim, B))
        r = self._check("last_rewards", last_rewards, self.n_obj, B)
        rows = None
        if live is not None:
            live = np.asarray(live)
            if live.shape != (B,) or live.dtype != bool:
                raise ValueError(f"{self.method}: live must be a bool mask of shape ({B},), "
                                 f"got {live.dtype} {live.shape}")
            if not live.all():
                rows = torch.from_numpy(np.flatnonzero(live)).to(self.device)
        if self.t > 0:
            self.g = self.g - self.norm.reward(r)
        with self.autocast():
            a = self._act_rows(o, rows).float()
        self.t += 1
        return self.norm.action_out(a).to("cpu", torch.float32).numpy()
