"""Evaluation over the preference simplex, for any policy artifact and for the behaviour row.

Protocol (paper section 6; ``docs/evaluation.md`` "Protocol"):

* the preference lattice :func:`peda.preferences.simplex_grid` with step ``1/500`` for two
  objectives (501 points) and ``1/24`` for three (325 points), configurable;
* ``episodes`` roll-outs per lattice point (paper: 5) with random resets; the per-point
  return vector is the element-wise **median** over the episodes (the paper's text; its
  appendix says mean, available as ``aggregate="mean"``);
* common random numbers: episode ``e`` of *every* lattice point, of *every* method and of
  the behaviour row starts from reset seed :func:`reset_seeds` ``(seed)[e]``, so methods
  differ only by their actions;
* all points x episodes run in lockstep in one :class:`peda.envs.BatchedEnv`, with one
  batched policy call per env step;
* a policy that adapts at deployment (``policy.adaptation_rounds > 0``, PRMORL's
  regularisation weight adaptation) first runs that many rounds of the same points x
  episodes from other reset seeds (:func:`adaptation_seeds`), each round's return vectors
  handed to ``policy.observe_returns``; only the round after them is measured
  (``docs/evaluation.md`` "Deployment-time adaptation");
* initial return targets come from the RTG regressor (``peda.rtg``); metrics are computed
  on raw return vectors: hypervolume (reference 0), sparsity, expected utility,
  cardinality (:func:`peda.metrics.all_metrics`, expected utility over the lattice
  itself) and the return-following error ``mean_p |w_p . G_p - w_p . g_p|`` between the
  achieved (aggregated) return ``G_p`` and the conditioned target ``g_p``, and their
  correlation over the lattice (:func:`return_following_corr`).

The behaviour (B) row (the paper's B: the behaviour policy's hypervolume, evaluated the
same way) wraps the ensemble as a policy, :class:`peda.behavior.policy.BehaviorPolicy`: the closest policy per
lattice point (Appendix B) and the dataset's expert or amateur action rule (Appendix C,
``docs/datasets.md``).

Results: ``PATH.json`` and ``PATH.npz``, written and read by :mod:`peda.results`.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from peda.errors import check_size
from peda.provenance import (check_writable, provenance, read_json,
                             refuse_output_over_input)
# EvaluationError is shared with the result files (bad input or a bad result file).
from peda.results import EvaluationError, write_result
from peda.vocab import ENV_IDS, EVAL_LATTICE_DIVISIONS, QUALITIES

#: How the episodes of one lattice point are combined (paper text: median).
AGGREGATES = ("median", "mean")
#: Lattice divisions per number of objectives (paper section 6: 501 and 325 points).
DEFAULT_DIVISIONS = EVAL_LATTICE_DIVISIONS
DEFAULT_EPISODES = 5
#: The size bound of one evaluation (docs/faults.md): the episodes stepped in lockstep
#: (policies x lattice points x episodes), far above the paper's 501 x 5 and 325 x 5.
MAX_ROLLOUTS = 200_000
# Keys of the per-episode seed derivation: a domain tag keeps evaluation resets apart from
# other uses of the same user seed (e.g. the B row's amateur noise, peda.behavior.policy).
_RESET_TAG = 0x5EED
#: Separates the adaptation rounds' reset seeds from the measured episodes' (:func:`adaptation_seeds`).
_ADAPT_TAG = 0xADA7


#: ``peda evaluate --precision``: the forward pass as the artifact was trained, under bf16
#: autocast, in float32, or ``auto``: bf16 where the hardware multiplies bf16 natively
#: (:func:`native_bf16`), else float32.
PRECISIONS = ("trained", "bf16", "fp32", "auto")


def native_bf16(device: str = "cpu") -> bool:
    """Does ``device`` multiply bf16 matrices natively? A CUDA device that supports bf16, or
    a CPU with AMX or AVX512-BF16. Elsewhere (e.g. an AVX2-only CPU) torch emulates bf16 and
    a transformer's forward pass under autocast is 9-12x slower than float32, not ~2x faster
    (docs/evaluation.md "Precision")."""
    import torch

    if str(device).startswith("cuda"):
        return torch.cuda.is_available() and torch.cuda.is_bf16_supported()
    probes = ("_is_amx_tile_supported", "_is_avx512_bf16_supported")
    return any(bool(getattr(torch.cpu, name, lambda: False)()) for name in probes)


# --- protocol pieces -----------------------------------------------------------------------
def default_divisions(n_obj: int) -> int:
    """The paper's lattice step for ``n_obj`` objectives (500 for 2, 24 for 3)."""
    try:
        return DEFAULT_DIVISIONS[n_obj]
    except KeyError:
        raise EvaluationError(f"no default lattice for {n_obj} objectives; "
                              f"pass --divisions") from None


def config_divisions(eval_cfg: dict, env_id: str) -> int:
    """The lattice step 1/N a config's ``eval`` block gives ``env_id``: its
    ``divisions_by_env`` entry, else ``divisions_2obj`` / ``divisions_3obj`` by its number of
    objectives. One rule for the default run (``Plan.divisions``) and the budget study."""
    from peda.envs import get_task

    by_env = eval_cfg.get("divisions_by_env") or {}
    if env_id in by_env:
        return int(by_env[env_id])
    return int(eval_cfg["divisions_3obj" if get_task(env_id).n_obj == 3 else "divisions_2obj"])


def lattice(n_obj: int, divisions: int | None = None) -> np.ndarray:
    """The evaluation preferences: the simplex lattice with step ``1/divisions``."""
    from peda.preferences import simplex_grid

    d = default_divisions(n_obj) if divisions is None else int(divisions)
    if d < 1:
        raise EvaluationError(f"empty preference lattice: divisions must be >= 1, got {d}")
    from peda.envs.batched import ENV_STATE_BYTES

    n_points = math.comb(d + n_obj - 1, n_obj - 1)
    check_size(f"the preference lattice of {d} divisions", n_points, MAX_ROLLOUTS,
               ENV_STATE_BYTES, "memory for its roll-outs (one environment per point)",
               unit="points")
    return simplex_grid(n_obj, d)


def reset_seeds(seed: int, episodes: int) -> np.ndarray:
    """Reset seed of episode ``e`` (0-based) for evaluation seed ``seed``.

    Derived from ``(seed, e)`` through ``numpy.random.SeedSequence`` so that nearby user
    seeds do not share episodes; the same for every lattice point and every method
    (common random numbers).
    """
    if episodes < 1:
        raise EvaluationError(f"episodes must be >= 1, got {episodes}")
    return np.array([int(np.random.SeedSequence([_RESET_TAG, int(seed), e]).generate_state(1)[0])
                     for e in range(episodes)], dtype=np.int64)


def adaptation_seeds(seed: int, round_: int, episodes: int) -> np.ndarray:
    """Reset seeds of the deployment-adaptation round ``round_`` (0-based) of evaluation seed
    ``seed``: drawn like :func:`reset_seeds` under another tag, so the episodes a policy
    adapts on are never the ones it is measured on."""
    if episodes < 1:
        raise EvaluationError(f"episodes must be >= 1, got {episodes}")
    return np.array([int(np.random.SeedSequence([_ADAPT_TAG, int(seed), int(round_), e])
                         .generate_state(1)[0]) for e in range(episodes)], dtype=np.int64)


def aggregate_returns(returns: np.ndarray, how: str = "median") -> np.ndarray:
    """Per-point return vector from ``returns (P, E, n_obj)``: element-wise median or mean."""
    if how == "median":
        return np.median(returns, axis=1)
    if how == "mean":
        return returns.mean(axis=1)
    raise EvaluationError(f"unknown aggregate {how!r}; expected one of {AGGREGATES}")


def return_following_error(prefs: np.ndarray, achieved: np.ndarray, targets: np.ndarray) -> float:
    """``mean_p |w_p . G_p - w_p . g_p|``: how far the achieved weighted return lands from
    the weighted return the policy was conditioned on (raw return units)."""
    w = np.asarray(prefs, dtype=np.float64)
    return float(np.abs((w * achieved).sum(axis=1) - (w * targets).sum(axis=1)).mean())


def return_following_corr(prefs: np.ndarray, achieved: np.ndarray, targets: np.ndarray) -> float:
    """Return following as one number: per objective, the Pearson correlation over the
    lattice points of the conditioned return ``g_p[j]`` and the achieved ``G_p[j]``, averaged
    over the objectives (paper Figure 3 plots the two). Near 1: each objective's return rises
    and falls with its target across the preferences; near 0 or below: the targets are not
    followed. An objective whose targets or returns are constant is left out; NaN if all are.
    (``prefs`` is unused: the targets already carry the preference.)"""
    x = np.asarray(targets, dtype=np.float64)
    y = np.asarray(achieved, dtype=np.float64)
    x, y = x - x.mean(axis=0), y - y.mean(axis=0)
    den = np.sqrt((x * x).sum(axis=0) * (y * y).sum(axis=0))
    ok = den > 0
    if not ok.any():
        return float("nan")
    return float(((x * y).sum(axis=0)[ok] / den[ok]).mean())


def summary_metrics(prefs: np.ndarray, aggregated: np.ndarray, targets: np.ndarray,
                    lengths: np.ndarray | None = None) -> dict:
    """The flat metrics dict of a result (all numbers; see the module docstring)."""
    from peda.metrics import all_metrics

    m = all_metrics(aggregated, weights=prefs)
    m["return_following_error"] = return_following_error(prefs, aggregated, targets)
    m["return_following_corr"] = return_following_corr(prefs, aggregated, targets)
    if lengths is not None:
        m["mean_episode_length"] = float(np.mean(lengths))
    return {k: (int(v) if k == "cardinality" else float(v)) for k, v in m.items()}


# --- the evaluator -------------------------------------------------------------------------
@dataclass
class EvalResult:
    """Per-point results of one lattice evaluation (shapes in the module docstring)."""

    env_id: str
    prefs: np.ndarray  # (P, n_obj)
    targets: np.ndarray  # (P, n_obj)
    returns: np.ndarray  # (P, E, n_obj)
    lengths: np.ndarray  # (P, E)
    aggregate: str = "median"
    seed: int = 0
    extra: dict = field(default_factory=dict)

    @property
    def aggregated(self) -> np.ndarray:
        return aggregate_returns(self.returns, self.aggregate)

    @property
    def n_points(self) -> int:
        return int(self.prefs.shape[0])

    @property
    def episodes(self) -> int:
        return int(self.returns.shape[1])

    def metrics(self) -> dict:
        return summary_metrics(self.prefs, self.aggregated, self.targets, self.lengths)

    def arrays(self) -> dict[str, np.ndarray]:
        return {"prefs": self.prefs, "targets": self.targets, "returns": self.returns,
                "aggregated": self.aggregated, "lengths": self.lengths}


def _check_inputs(policy, env_id: str, prefs, targets, n_obj: int):
    pol_env = getattr(policy, "env_id", None)
    if pol_env is not None and pol_env != env_id:
        raise EvaluationError(f"the policy was trained on {pol_env}, not on the requested {env_id}")
    pol_obj = getattr(policy, "n_obj", None)
    if pol_obj is not None and int(pol_obj) != n_obj:
        raise EvaluationError(f"the policy has {pol_obj} objectives, {env_id} has {n_obj}")
    P = np.asarray(prefs, dtype=np.float64)
    if P.ndim != 2 or P.shape[0] == 0:
        raise EvaluationError(f"empty preference lattice (shape {P.shape})")
    if P.shape[1] != n_obj:
        raise EvaluationError(f"preferences have {P.shape[1]} objectives, {env_id} has {n_obj}")
    if targets is None:
        T = np.zeros_like(P)
    else:
        T = np.asarray(targets, dtype=np.float64)
        if T.shape != P.shape:
            raise EvaluationError(f"targets must have the shape of the preferences {P.shape}, "
                                  f"got {T.shape}")
        if not np.isfinite(T).all():
            raise EvaluationError("targets are not finite")
    return P, T


def evaluate_policy(policy, env_id: str, prefs, targets=None, episodes: int = DEFAULT_EPISODES,
                    seed: int = 0, aggregate: str = "median", progress: bool = True,
                    max_episode_steps: int | None = None, env=None,
                    desc: str | None = None) -> EvalResult:
    """Roll ``policy`` out on every preference row ``episodes`` times, all in lockstep.

    ``policy`` is anything with the method contract (``docs/architecture.md``):
    ``reset(prefs (B, n_obj), targets (B, n_obj))`` and ``act(obs (B, obs_dim),
    last_rewards (B, n_obj), live (B,)) -> (B, act_dim)``, ``B = len(prefs) * episodes``,
    ``live`` the episodes still running (the actions of the others are ignored); row
    ``p * episodes + e`` is episode ``e`` of point ``p``, started from reset seed
    ``reset_seeds(seed, episodes)[e]``. ``env`` may replace the default
    ``BatchedEnv(env_id, B)`` by any object with its interface (tests use scripted envs).
    """
    from peda.envs import get_task
    from peda.envs.batched import ENV_STATE_BYTES

    if aggregate not in AGGREGATES:
        raise EvaluationError(f"unknown aggregate {aggregate!r}; expected one of {AGGREGATES}")
    n_obj = get_task(env_id).n_obj
    P, T = _check_inputs(policy, env_id, prefs, targets, n_obj)
    n_pts = P.shape[0]
    B = n_pts * episodes
    check_size(f"the lockstep batch ({n_pts:,} points x {episodes:,} episodes)", B,
               MAX_ROLLOUTS, ENV_STATE_BYTES, "memory", unit="environments")
    seeds = reset_seeds(seed, episodes)
    if env is None:
        from peda.envs import MAX_EPISODE_STEPS, BatchedEnv

        env = BatchedEnv(env_id, B, max_episode_steps=max_episode_steps or MAX_EPISODE_STEPS)
    elif getattr(env, "num_envs", B) != B:
        raise EvaluationError(f"env has {env.num_envs} slots, the evaluation needs {B}")
    rounds = int(getattr(policy, "adaptation_rounds", 0) or 0)
    for k in range(rounds):
        adapt_returns, _ = _roll_out(policy, env, np.tile(adaptation_seeds(seed, k, episodes), n_pts),
                                     P, T, episodes, n_obj, progress,
                                     f"adapt {k + 1}/{rounds} {n_pts} points x {episodes} on {env_id}")
        policy.observe_returns(adapt_returns)
    returns, lengths = _roll_out(policy, env, np.tile(seeds, n_pts), P, T, episodes, n_obj,
                                 progress, desc or f"evaluate {n_pts} points x {episodes} on {env_id}")
    return EvalResult(env_id, P, T, returns.reshape(n_pts, episodes, n_obj),
                      lengths.reshape(n_pts, episodes), aggregate, int(seed))


def _roll_out(policy, env, reset_seeds_, P, T, episodes, n_obj, progress, desc):
    """One lockstep roll-out of every point x episode; (returns (B, n_obj), lengths (B,))."""
    B = len(reset_seeds_)
    obs = env.reset(reset_seeds_)
    policy.reset(np.repeat(P, episodes, axis=0), np.repeat(T, episodes, axis=0))
    last = np.zeros((B, n_obj))
    returns = np.zeros((B, n_obj))
    lengths = np.zeros(B, dtype=np.int64)
    steps = range(int(env.max_episode_steps))
    if progress:
        from tqdm import tqdm

        steps = tqdm(steps, desc=desc, unit="step", leave=False, file=sys.stderr)
    for t in steps:
        if env.done.all():
            break
        live = ~env.done
        actions = np.asarray(policy.act(obs, last, live), dtype=np.float64)
        if actions.shape != (B, env.act_dim):
            raise EvaluationError(f"policy.act returned shape {actions.shape}, expected "
                                  f"{(B, env.act_dim)}")
        if not np.isfinite(actions[live]).all():
            raise EvaluationError(f"policy returned non-finite actions at step {t}")
        obs, rewards, _, _, active = env.step(actions)
        returns += rewards
        lengths += active
        last = rewards
    return returns, lengths


# --- the behaviour row ---------------------------------------------------------------------
def evaluate_behavior(ensemble, quality: str, prefs, episodes: int = DEFAULT_EPISODES,
                      seed: int = 0, aggregate: str = "median", progress: bool = True,
                      **kwargs) -> EvalResult:
    """The B row: :func:`evaluate_policy` on :class:`BehaviorPolicy` (targets: recorded G)."""
    from peda.behavior.policy import BehaviorPolicy

    pol = BehaviorPolicy(ensemble, quality, seed)
    return evaluate_policy(pol, ensemble.env_id, prefs, pol.conditioned_returns(prefs),
                           episodes, seed, aggregate, progress,
                           desc=f"behaviour ({quality}) on {ensemble.env_id}", **kwargs)


def dataset_return_stats(path: str | os.PathLike, env_id: str | None = None,
                         quality: str | None = None) -> dict:
    """Return statistics of a dataset's own trajectories: hypervolume, per-objective and
    weighted (``w_traj . G_traj``) min and max.

    Keeps only the per-trajectory ``returns`` and ``preferences`` (the step arrays of a
    50,000-trajectory file are large), but reads the whole file through the verified reader
    (:func:`peda.datasets.read_verified`: finite values, the recorded content hash), so a
    file every other stage refuses is refused here too; checks the file's environment and
    quality.
    """
    from peda.datasets import DatasetError, read_verified
    from peda.metrics import hypervolume, sparsity

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"dataset file not found: {path}")
    file_env, meta, arrays = read_verified(path, ("returns", "preferences"))
    G, W = arrays["returns"], arrays["preferences"]
    if env_id is not None and file_env != env_id:
        raise EvaluationError(f"dataset {path} is for {file_env}, not {env_id}")
    if quality is not None and meta.get("quality") not in (None, quality):
        raise EvaluationError(f"dataset {path} is {meta.get('quality')} data, not {quality}")
    if G.ndim != 2 or G.shape[0] == 0 or W.shape != G.shape:
        raise DatasetError(f"{path}: returns/preferences have shapes {G.shape}/{W.shape}")
    wg = (W * G).sum(axis=1)
    return {
        "path": str(path), "name": path.stem, "n_traj": int(G.shape[0]),
        "hypervolume": hypervolume(G), "sparsity": sparsity(G),
        "return_min": G.min(axis=0).tolist(), "return_max": G.max(axis=0).tolist(),
        "weighted_return_min": float(wg.min()), "weighted_return_max": float(wg.max()),
    }


# --- the command line ----------------------------------------------------------------------
def _recorded_rtg(meta: dict, policy_dir: Path):
    """The RTG regressor recorded in ``policy.json``: an embedded regressor JSON (returned
    as a dict) or a path (absolute, cwd- or artifact-relative); None when there is none."""
    ref = meta.get("rtg_path") or meta.get("rtg")
    if isinstance(ref, dict):
        if "coef" in ref and "intercept" in ref:
            return ref
        ref = ref.get("path")
    if not isinstance(ref, str) or not ref:
        return None
    p = Path(ref)
    if p.is_absolute() or p.exists():
        return p
    return policy_dir / p


def policy_targets(policy, policy_dir: Path, meta: dict, prefs: np.ndarray,
                   rtg: str | None = None) -> tuple[np.ndarray, str | None]:
    """Initial targets for ``prefs``: ``--rtg`` file, else the regressor recorded with the
    policy (a path in ``policy.json`` or a ``policy.rtg`` object). Returns (targets, path)."""
    from peda.rtg import RTGRegressor

    path = Path(rtg) if rtg else _recorded_rtg(meta, policy_dir)
    if isinstance(path, dict):
        reg = RTGRegressor.from_json(path, source=f"{policy_dir / 'policy.json'} 'rtg'")
        path = None
    elif path is None:
        reg = getattr(policy, "rtg", None)
        if reg is None or not hasattr(reg, "predict"):
            raise EvaluationError(f"{policy_dir / 'policy.json'} records no RTG regressor; "
                                  f"pass --rtg")
    elif not path.is_file():
        raise FileNotFoundError(f"RTG regressor file not found: {path}")
    else:
        reg = RTGRegressor.load(path)
    reg_env = getattr(reg, "env_id", None)
    if reg_env and reg_env != policy.env_id:
        raise EvaluationError(f"RTG regressor {path or 'in policy.json'} is for {reg_env}, the "
                              f"policy for {policy.env_id}")
    targets = np.asarray(reg.predict(prefs), dtype=np.float64)
    if targets.shape != prefs.shape:
        raise EvaluationError(f"RTG regressor {path or 'in policy.json'} predicts shape "
                              f"{targets.shape} for preferences {prefs.shape} (wrong number of "
                              f"objectives?)")
    return targets, (str(path) if path is not None else None)


def _policy_identity(meta: dict, policy_dir: Path) -> tuple[str | None, int | None]:
    """Dataset name and training seed of a policy artifact: from ``policy.json``, else from
    the ``results/models/{method}/{dataset}/seed{S}`` layout."""
    data = meta.get("data") if isinstance(meta.get("data"), dict) else {}
    dataset = (meta.get("dataset") or meta.get("dataset_name") or data.get("name")
               or data.get("dataset"))
    if isinstance(dataset, dict):
        dataset = dataset.get("name")
    seed = meta.get("seed")
    if isinstance(dataset, str) and dataset.endswith(".h5"):
        dataset = Path(dataset).stem
    if dataset is None and policy_dir.parent.name:
        dataset = policy_dir.parent.name
    if seed is None and policy_dir.name.startswith("seed") and policy_dir.name[4:].isdigit():
        seed = int(policy_dir.name[4:])
    return (str(dataset) if dataset else None), (int(seed) if seed is not None else None)


class StackedPolicies:
    """Several policies behind one method contract: row block ``k`` (``rows`` rows each) is
    policy ``k``'s. Each policy sees exactly the rows it would see evaluated alone, so
    evaluating the seeds of a job together gives each seed its solo result."""

    def __init__(self, policies: list, rows: int):
        first = policies[0]
        for p in policies[1:]:
            if p.env_id != first.env_id or int(p.n_obj) != int(first.n_obj):
                raise EvaluationError(f"policies of one evaluation must share the environment; "
                                      f"got {first.env_id} and {p.env_id}")
        self.policies, self.rows = policies, int(rows)
        self.env_id, self.n_obj, self.method = first.env_id, first.n_obj, first.method
        rounds = {int(getattr(p, "adaptation_rounds", 0) or 0) for p in policies}
        if len(rounds) > 1:
            raise EvaluationError(f"policies of one evaluation must ask for the same number of "
                                  f"adaptation rounds; got {sorted(rounds)}")
        #: Every policy adapts as it would alone (the rounds are one roll-out for all).
        self.adaptation_rounds = rounds.pop()

    def _blocks(self, a):
        return [a[k * self.rows:(k + 1) * self.rows] for k in range(len(self.policies))]

    def reset(self, prefs, targets) -> None:
        for pol, w, g in zip(self.policies, self._blocks(prefs), self._blocks(targets)):
            pol.reset(w, g)

    def observe_returns(self, returns) -> None:
        for pol, G in zip(self.policies, self._blocks(np.asarray(returns))):
            pol.observe_returns(G)

    def act(self, obs, last_rewards, live=None) -> np.ndarray:
        live = self._blocks(live) if live is not None else [None] * len(self.policies)
        return np.concatenate([pol.act(o, r, m) for pol, o, r, m in
                               zip(self.policies, self._blocks(obs), self._blocks(last_rewards),
                                   live)])


def _check_outputs_writable(outs) -> None:
    """Before any roll-out: each result's JSON and npz can be written (docs/faults.md)."""
    from peda.results import npz_path

    for out in outs:
        check_writable(out)
        check_writable(npz_path(out))


def evaluate_seeds(policy_dirs, outs, divisions: int | None = None,
                   episodes: int = DEFAULT_EPISODES, seed: int = 0, aggregate: str = "median",
                   rtg: str | None = None, device: str = "cpu", progress: bool = True,
                   config: dict | None = None, precision: str = "trained") -> list[Path]:
    """Evaluate several policy artifacts (the seeds of one method and dataset) in ONE
    lock-step roll-out of ``len(policy_dirs) x points x episodes`` environments and write
    one result per policy (``outs[k]``: ``.json`` and ``.npz``), each the same bytes as
    evaluating that policy alone (:class:`StackedPolicies`). ``precision``: the policies'
    forward pass as trained, under bf16 autocast, in float32, or bf16 where the hardware
    has it (:data:`PRECISIONS`); the result records which ran (``provenance.config.bf16``)."""
    from peda.methods import load_policy

    if precision not in PRECISIONS:
        raise EvaluationError(f"unknown precision {precision!r}; expected one of {PRECISIONS}")
    dirs, outs = [Path(d) for d in policy_dirs], [Path(o) for o in outs]
    if not dirs or len(dirs) != len(outs):
        raise EvaluationError(f"{len(dirs)} policies but {len(outs)} output paths")
    refuse_output_over_input([("--out", o) for o in outs],
                             [("--policy", d, True) for d in dirs]
                             + ([("--rtg", rtg, True)] if rtg else []))
    _check_outputs_writable(outs)
    metas = [read_json(d / "policy.json", "policy artifact") for d in dirs]
    policies = [load_policy(d, device=device) for d in dirs]
    if precision != "trained":
        for d, p in zip(dirs, policies):
            if not hasattr(p, "bf16"):
                raise EvaluationError(f"the policy of {d} has no bf16 switch; evaluate it "
                                      f"with --precision trained")
            p.bf16 = precision == "bf16" or (precision == "auto"
                                         and native_bf16(getattr(p, "device", device)))
    prefs = lattice(int(policies[0].n_obj), divisions)
    tgt = [policy_targets(p, d, m, prefs, rtg) for p, d, m in zip(policies, dirs, metas)]
    K, P = len(dirs), prefs.shape[0]
    both = StackedPolicies(policies, P * episodes)
    res = evaluate_policy(both, both.env_id, np.tile(prefs, (K, 1)),
                          np.concatenate([t for t, _ in tgt]), episodes, seed, aggregate,
                          progress=progress,
                          desc=f"evaluate {K} x {P} points x {episodes} on {both.env_id}")
    written = []
    for k, (d, m, pol, (targets, rtg_path), out) in enumerate(zip(dirs, metas, policies, tgt,
                                                                  outs)):
        block = slice(k * P, (k + 1) * P)
        result = EvalResult(res.env_id, res.prefs[block], res.targets[block],
                            res.returns[block], res.lengths[block], aggregate, int(seed))
        dataset, train_seed = _policy_identity(m, d)
        inputs = {name: d / name for name in ("policy.json", "model.safetensors")
                  if (d / name).is_file()}
        if rtg_path:
            inputs["rtg"] = rtg_path
        cfg = {**(config or {"divisions": divisions, "episodes": episodes,
                             "aggregate": aggregate, "eval_seed": seed, "device": device}),
               "bf16": bool(getattr(pol, "bf16", False))}
        written.append(write_result(out, result, method=str(pol.method), dataset=dataset,
                                    seed=train_seed, extra={"policy": str(d), "rtg": rtg_path},
                                    prov=provenance(inputs=inputs, config=cfg)))
    return written


def _cmd_evaluate(args) -> int:
    import torch

    from peda.paths import seed_out_dirs

    # One thread unless asked: evaluation jobs run side by side on few cores.
    torch.set_num_threads(max(1, int(os.environ.get("PEDA_THREADS")
                                     or os.environ.get("OMP_NUM_THREADS") or 1)))
    policies, outs = list(args.policy), list(args.out)
    if args.seeds is not None:
        if len(policies) != 1 or len(outs) != 1:
            raise EvaluationError("with --seeds give one --policy and one --out, each a "
                                  "pattern with {seed}")
        policies = seed_out_dirs(args.seeds, policies[0], "--policy")
        outs = seed_out_dirs(args.seeds, outs[0], "--out")
    if len(policies) != len(outs):
        raise EvaluationError(f"{len(policies)} --policy but {len(outs)} --out")
    config = {"divisions": args.divisions, "episodes": args.episodes,
              "aggregate": args.aggregate, "eval_seed": args.seed, "device": args.device}
    for out in evaluate_seeds(policies, outs, args.divisions, args.episodes, args.seed,
                              args.aggregate, args.rtg, args.device, not args.no_progress,
                              config, args.precision):
        print(out)
    return 0

def _cmd_evaluate_behavior(args) -> int:
    from peda.behavior.ensemble import EnsembleError, load_ensemble

    try:
        ens = load_ensemble(args.env, root=args.behavior_dir)
    except EnsembleError as e:
        raise FileNotFoundError(str(e)) from None
    _check_outputs_writable([Path(args.out)])
    stats = None
    if args.dataset:
        stats = dataset_return_stats(args.dataset, env_id=args.env, quality=args.quality)
    prefs = lattice(ens.n_obj, args.divisions)
    result = evaluate_behavior(ens, args.quality, prefs, args.episodes, args.seed, args.aggregate,
                               progress=not args.no_progress)
    lo, hi = ens.region
    extra = {"quality": args.quality, "n_policies": ens.n_policies,
             "region": {"lo": lo.tolist(), "hi": hi.tolist()}}
    extra_metrics = {}
    if stats is not None:
        extra["dataset_returns"] = stats
        extra_metrics = {"dataset_hypervolume": stats["hypervolume"],
                         "dataset_sparsity": stats["sparsity"]}
    ens_dir = Path(args.behavior_dir) / args.env
    inputs = {"ensemble.json": ens_dir / "ensemble.json", "policies.npz": ens_dir / "policies.npz"}
    if args.dataset:
        inputs["dataset"] = args.dataset
    config = {"quality": args.quality, "divisions": args.divisions, "episodes": args.episodes,
              "aggregate": args.aggregate, "eval_seed": args.seed}
    dataset = Path(args.dataset).stem if args.dataset else Path(args.out).stem
    out = write_result(args.out, result, method="behavior", dataset=dataset, seed=None,
                       extra=extra, extra_metrics=extra_metrics,
                       prov=provenance(inputs=inputs, config=config))
    print(out)
    return 0


def _add_protocol_args(p: argparse.ArgumentParser, several: bool = False) -> None:
    p.add_argument("--out", required=True, nargs="+" if several else None,
                   help="result JSON (the .npz goes next to it)"
                        + ("; one per --policy" if several else ""))
    p.add_argument("--divisions", type=int, default=None,
                   help="lattice step 1/N (default 500 for 2 objectives, 24 for 3)")
    p.add_argument("--episodes", type=int, default=DEFAULT_EPISODES, help="episodes per point")
    p.add_argument("--aggregate", choices=AGGREGATES, default="median",
                   help="how the episodes of a point are combined (paper: median)")
    p.add_argument("--seed", type=int, default=0,
                   help="evaluation seed: episode e of every point resets from (seed, e)")
    p.add_argument("--no-progress", action="store_true")


def add_cli(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("evaluate", help="evaluate a policy artifact on the preference lattice",
                       description="Roll a trained policy out on the preference lattice and "
                                   "write per-point returns and summary metrics.")
    p.add_argument("--policy", required=True, nargs="+",
                   help="policy artifact directory (policy.json); several (e.g. the seeds of "
                        "one method and dataset) are rolled out together, one --out each; "
                        "with --seeds one pattern with {seed}")
    p.add_argument("--seeds", type=int, nargs="+", default=None,
                   help="the training seeds of the artifacts (POLICY and OUT contain {seed})")
    p.add_argument("--rtg", default=None,
                   help="RTG regressor JSON (default: the one recorded in policy.json)")
    p.add_argument("--device", default="cpu", choices=["cpu", "cuda", "auto"],
                   help="torch device of the policy (results are bit-reproducible on cpu)")
    p.add_argument("--precision", choices=PRECISIONS, default="trained",
                   help="the policy's forward pass: as trained (default), under bf16 autocast, "
                        "in float32, or auto: bf16 where the hardware multiplies bf16 natively "
                        "(AMX, AVX512-BF16, CUDA), else float32 (docs/evaluation.md)")
    _add_protocol_args(p, several=True)
    p.set_defaults(func=_cmd_evaluate)

    b = sub.add_parser("evaluate-behavior", help="evaluate the behaviour ensemble (the B row)",
                       description="Evaluate the behaviour ensemble on the preference lattice "
                                   "with the dataset's action rule (the tables' B column).")
    b.add_argument("--env", required=True, choices=ENV_IDS, metavar="ENV",
                   help=f"environment id: {', '.join(ENV_IDS)}")
    b.add_argument("--quality", required=True, choices=QUALITIES)
    b.add_argument("--behavior-dir", default="data/behavior", help="ensembles root (ROOT/ENV)")
    b.add_argument("--dataset", default=None,
                   help="dataset .h5: also report its own trajectory returns' hypervolume")
    _add_protocol_args(b)
    b.set_defaults(func=_cmd_evaluate_behavior)
