"""D4MORL collection: the paper's Algorithm 1 on the shipped behaviour ensembles.

``docs/datasets.md`` ("Algorithm 1, as implemented"); paper section 4 and appendices B-C. For each of ``n_traj`` trajectories:
sample a preference from the distribution over the ensemble's achievable region, pick the
closest policy (``argmin_b ||w - w_hat_b||``), reset the environment with reset noise, and
roll out until termination or the 500-step cut, acting with the expert or amateur rule.

Hundreds of episodes run in lockstep on a :class:`peda.envs.BatchedEnv` with one batched
policy call per env step; a slot whose episode ended is refilled with the next trajectory
at once. Finished trajectories are written in index order through
:class:`peda.datasets.DatasetWriter` in chunks, so memory stays bounded by the batch, not
by the dataset.

Determinism: trajectory ``i`` draws its preference, reset seed and action noise from its
own streams ``SeedSequence(seed, spawn_key=(i, k))`` (``k`` = 0, 1, 2), and the policy
forward pass gives every row the same bits whatever else is in the batch
(:func:`rowwise_act`), so the content (``meta["content_hash"]``) does not depend on the
batch size.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from peda.behavior.policy import (P_FIRST_BRANCH, SCALE_HIGH, SCALE_LOW, ActionRule,
                                 random_first_branch, rowwise_act)
from peda.datasets import DatasetWriter
from peda.vocab import DIST_LABELS, DISTRIBUTIONS, ENV_IDS, MAX_EPISODE_STEPS, QUALITIES, dataset_name

#: Size bounds of one collection (docs/faults.md), far above the paper's 50,000
#: trajectories and the default 256 episodes stepped together.
MAX_TRAJECTORIES = 1_000_000
MAX_BATCH_SIZE = 16_384
GENERATOR = "peda.collect"
#: Bump when a change alters the content produced for the same inputs.
GENERATOR_VERSION = 1

#: Per-trajectory random streams: spawn_key = (trajectory index, purpose).
STREAM_PREFERENCE, STREAM_RESET, STREAM_ACTION = 0, 1, 2

def trajectory_streams(seed: int, index: int) -> tuple[np.random.Generator, int, np.random.Generator]:
    """``(preference rng, reset seed, action-noise rng)`` of trajectory ``index``.

    Derived from ``SeedSequence(seed, spawn_key=(index, k))`` only, so any trajectory can
    be regenerated alone and the batch it ran in does not matter.
    """
    def ss(k):
        return np.random.SeedSequence(seed, spawn_key=(int(index), k))

    reset_seed = int(ss(STREAM_RESET).generate_state(1, np.uint64)[0] >> np.uint64(1))
    return (np.random.default_rng(ss(STREAM_PREFERENCE)), reset_seed,
            np.random.default_rng(ss(STREAM_ACTION)))


@dataclass
class CollectConfig:
    """Arguments of one collection run (all recorded in ``meta["config"]``)."""

    env_id: str
    quality: str
    dist: str
    n_traj: int
    seed: int = 0
    batch_size: int = 256
    alpha_max: float = 1e7
    behavior_dir: str = "data/behavior"
    max_episode_steps: int = MAX_EPISODE_STEPS
    chunk_steps: int = 200_000

    def validate(self) -> "CollectConfig":
        from peda.envs import get_task
        from peda.envs.batched import ENV_STATE_BYTES
        from peda.errors import check_size

        task = get_task(self.env_id)
        if self.quality not in QUALITIES:
            raise ValueError(f"unknown quality {self.quality!r}; expected one of "
                             f"{', '.join(QUALITIES)}")
        if self.dist not in DISTRIBUTIONS:
            raise ValueError(f"unknown preference distribution {self.dist!r}; expected one of "
                             f"{', '.join(DISTRIBUTIONS)}")
        for name in ("n_traj", "batch_size", "max_episode_steps", "chunk_steps"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v <= 0:
                raise ValueError(f"{name} must be a positive integer, got {v!r}")
        # A lower bound per step: the float32 observations and float64 rewards alone.
        per_step = 4 * task.obs_dim + 8 * task.n_obj
        check_size("n_traj", self.n_traj, MAX_TRAJECTORIES, self.max_episode_steps * per_step,
                   "disk for the dataset (uncompressed, at the episode limit)",
                   unit="trajectories")
        check_size("batch_size", self.batch_size, MAX_BATCH_SIZE,
                   ENV_STATE_BYTES + self.max_episode_steps * per_step, "memory",
                   unit="episodes in lockstep")
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)) or self.seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {self.seed!r}")
        if not (np.isfinite(self.alpha_max) and self.alpha_max > 0):
            raise ValueError(f"alpha_max must be a positive finite number, got {self.alpha_max!r}")
        return self


class _Slots:
    """Per-slot step buffers of the episodes in flight (bounded by batch x 500 steps)."""

    def __init__(self, n: int, T: int, obs_dim: int, act_dim: int, n_obj: int, n_u: int):
        self.obs = np.zeros((n, T, obs_dim), np.float32)
        self.act = np.zeros((n, T, act_dim), np.float32)
        self.rew = np.zeros((n, T, n_obj), np.float64)
        self.noise = np.zeros((n, T, n_u), np.float64)
        self.traj = np.full(n, -1, np.int64)  # trajectory index in each slot, -1 idle
        self.pid = np.zeros(n, np.int64)
        self.t = np.zeros(n, np.int64)


def collect(cfg: CollectConfig, out: str | Path, progress: bool = True,
            command: list[str] | None = None, ensemble=None) -> Path:
    """Run Algorithm 1 for ``cfg`` and write the dataset to ``out`` (atomically).

    ``ensemble`` overrides loading ``cfg.behavior_dir/cfg.env_id`` (tests, benchmarks).
    Returns the final path. On any error or interrupt nothing is left at ``out``.
    """
    from peda.behavior.ensemble import load_ensemble
    from peda.envs import BatchedEnv
    from peda.preferences import sample_preferences

    from peda.provenance import check_writable

    cfg.validate()
    out = check_writable(out)   # before the ensemble, the environments and the roll-outs
    ens = ensemble if ensemble is not None else load_ensemble(cfg.env_id, root=cfg.behavior_dir)
    if ens.env_id != cfg.env_id:
        raise ValueError(f"behaviour ensemble is for {ens.env_id}, not {cfg.env_id}")
    lo, hi = ens.region
    n_slots = min(cfg.batch_size, cfg.n_traj)
    env = BatchedEnv(cfg.env_id, n_slots, max_episode_steps=cfg.max_episode_steps)
    rule = ActionRule(cfg.env_id, cfg.quality, env.action_low, env.action_high)
    T = cfg.max_episode_steps
    slots = _Slots(n_slots, T, env.obs_dim, env.act_dim, env.reward_dim, rule.n_uniforms)
    # Per-trajectory fields of every trajectory are small (n_traj rows) and kept whole.
    prefs = np.zeros((cfg.n_traj, env.reward_dim))
    reset_seeds = np.zeros(cfg.n_traj, np.int64)
    policy_ids = np.zeros(cfg.n_traj, np.int64)

    def start(slot_idx: np.ndarray, traj_idx: np.ndarray) -> None:
        for s, i in zip(slot_idx.tolist(), traj_idx.tolist()):
            pref_rng, reset_seed, act_rng = trajectory_streams(cfg.seed, i)
            w = sample_preferences(cfg.dist, 1, lo, hi, pref_rng, alpha_max=cfg.alpha_max)[0]
            prefs[i], reset_seeds[i] = w, reset_seed
            if rule.n_uniforms:
                slots.noise[s] = act_rng.random((T, rule.n_uniforms))
        pids = ens.select(prefs[traj_idx])
        policy_ids[traj_idx] = pids
        slots.traj[slot_idx], slots.pid[slot_idx], slots.t[slot_idx] = traj_idx, pids, 0
        env.reset_some(slot_idx, reset_seeds[traj_idx])

    done_traj: dict[int, dict] = {}  # finished, waiting for lower indices to be written
    pending: list[dict] = []
    pending_steps = 0
    next_write = 0
    stats = {"terminated": 0, "timeouts": 0}

    from tqdm import tqdm

    t0 = time.perf_counter()
    total_steps = 0
    with DatasetWriter(out, cfg.env_id, env.obs_dim, env.act_dim, env.reward_dim) as writer, \
            tqdm(total=cfg.n_traj, desc=f"collect {cfg.env_id} {cfg.quality} {cfg.dist}",
                 unit="traj", disable=not progress) as bar:
        next_traj = n_slots
        start(np.arange(n_slots), np.arange(n_slots))
        while True:
            active = np.flatnonzero(slots.traj >= 0)
            if active.size == 0:
                break
            # The policy sees the observation as stored (float32), so every stored action
            # is exactly reproducible from the stored observation and policy id.
            obs = env.obs[active].astype(np.float32)
            ts = slots.t[active]
            expert = rowwise_act(ens, obs, slots.pid[active])
            acts = rule(expert, slots.noise[active, ts] if rule.n_uniforms else None)
            full = np.zeros((n_slots, env.act_dim))
            full[active] = acts
            slots.obs[active, ts] = obs
            slots.act[active, ts] = acts
            _, rewards, terminated, truncated, _ = env.step(full)
            slots.rew[active, ts] = rewards[active]
            slots.t[active] += 1
            total_steps += active.size
            ended = active[terminated[active] | truncated[active]]
            for s in ended.tolist():
                L = int(slots.t[s])
                i = int(slots.traj[s])
                term = np.zeros(L, bool)
                tout = np.zeros(L, bool)
                term[-1] = bool(terminated[s])
                tout[-1] = bool(truncated[s]) and not term[-1]
                stats["terminated" if term[-1] else "timeouts"] += 1
                rew = slots.rew[s, :L].copy()
                done_traj[i] = {
                    "observations": slots.obs[s, :L].copy(), "actions": slots.act[s, :L].copy(),
                    "raw_rewards": rew, "terminals": term, "timeouts": tout,
                    "returns": rew.sum(axis=0), "lengths": L,
                    "final_observations": env.obs[s].astype(np.float32),
                }
                slots.traj[s] = -1
            if ended.size:
                n_new = min(ended.size, cfg.n_traj - next_traj)
                if n_new:
                    start(ended[:n_new], np.arange(next_traj, next_traj + n_new))
                    next_traj += n_new
                while next_write in done_traj:
                    tr = done_traj.pop(next_write)
                    tr["index"] = next_write
                    pending.append(tr)
                    pending_steps += tr["lengths"]
                    next_write += 1
                if pending_steps >= cfg.chunk_steps:
                    _flush(writer, pending, prefs, policy_ids, reset_seeds)
                    pending, pending_steps = [], 0
                bar.update(int(ended.size))
                bar.set_postfix(steps_per_s=f"{total_steps / (time.perf_counter() - t0):.0f}",
                                refresh=False)
        _flush(writer, pending, prefs, policy_ids, reset_seeds)
        meta = _meta(cfg, ens, writer, stats, command)
        path = writer.close(meta)
    return path


def _flush(writer: DatasetWriter, trajs: list[dict], prefs, policy_ids, reset_seeds) -> None:
    if not trajs:
        return
    idx = np.array([t["index"] for t in trajs], np.int64)
    batch = {name: np.concatenate([t[name] for t in trajs])
             for name in ("observations", "actions", "raw_rewards", "terminals", "timeouts")}
    batch.update({
        "returns": np.stack([t["returns"] for t in trajs]),
        "lengths": np.array([t["lengths"] for t in trajs], np.int64),
        "final_observations": np.stack([t["final_observations"] for t in trajs]),
        "preferences": prefs[idx], "policy_ids": policy_ids[idx], "reset_seeds": reset_seeds[idx],
    })
    writer.append(batch)


def _meta(cfg: CollectConfig, ens, writer: DatasetWriter, stats: dict, command) -> dict:
    from peda.provenance import provenance

    config = dataclasses.asdict(cfg)
    lo, hi = ens.region
    return {
        "name": dataset_name(cfg.env_id, cfg.n_traj, cfg.quality, cfg.dist),
        "env_id": cfg.env_id, "quality": cfg.quality, "dist": cfg.dist,
        "dist_label": DIST_LABELS[cfg.dist], "variant": None,
        "n_traj": writer.n_traj, "n_steps": writer.n_steps,
        "n_terminated": stats["terminated"], "n_timeouts": stats["timeouts"],
        "mean_length": writer.n_steps / max(writer.n_traj, 1),
        "generator": GENERATOR, "generator_version": GENERATOR_VERSION,
        "config": config, "seed": cfg.seed,
        "seeding": "per trajectory i: numpy SeedSequence(seed, spawn_key=(i, k)); k=0 "
                   "preference, k=1 reset seed (63-bit), k=2 action-rule noise",
        "action_rule": {"p_first": P_FIRST_BRANCH, "scale": [SCALE_LOW, SCALE_HIGH],
                        "random_first_branch": (cfg.quality == "amateur"
                                                and random_first_branch(cfg.env_id))},
        "behavior": {"policies_sha256": ens.meta.get("policies_sha256"),
                     "n_policies": ens.n_policies, "region_lo": lo.tolist(),
                     "region_hi": hi.tolist()},
        # No time or host: a re-collection gives the same bytes, so nothing downstream
        # reruns (the time goes to the log, see _collect_cmd).
        "provenance": provenance(command, config=config, run_specific=False),
    }


# --- CLI -----------------------------------------------------------------------------------
def add_cli(sub) -> None:
    p = sub.add_parser("collect", help="collect one D4MORL dataset (Algorithm 1)",
                       description="Roll out the behaviour ensemble under a preference "
                                   "distribution and write a D4MORL dataset (HDF5).")
    p.add_argument("--env", required=True, choices=ENV_IDS, metavar="ENV",
                   help=f"environment id: {', '.join(ENV_IDS)}")
    p.add_argument("--quality", required=True, choices=QUALITIES)
    p.add_argument("--dist", required=True, choices=DISTRIBUTIONS,
                   help=", ".join(f"{d} ({DIST_LABELS[d]})" for d in DISTRIBUTIONS))
    p.add_argument("--n-traj", type=int, required=True)
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--out", required=True, help="output file, e.g. data/d4morl/ENV/NAME.h5")
    p.add_argument("--behavior-dir", default="data/behavior",
                   help="root of the shipped ensembles (reads DIR/ENV)")
    p.add_argument("--batch-size", type=int, default=256, help="episodes stepped in lockstep")
    p.add_argument("--alpha-max", type=float, default=1e7,
                   help="upper Dirichlet concentration of Med-H/Low-H (paper appendix: 1e6)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_collect_cmd)


def _collect_cmd(args) -> int:
    import socket
    import sys

    from peda.behavior.ensemble import EnsembleError
    from peda.errors import CLIError

    cfg = CollectConfig(args.env, args.quality, args.dist, args.n_traj, args.seed,
                        batch_size=args.batch_size, alpha_max=args.alpha_max,
                        behavior_dir=args.behavior_dir)
    t0 = time.perf_counter()
    try:
        path = collect(cfg, args.out, progress=not args.no_progress, command=sys.argv)
    except EnsembleError as e:
        raise CLIError(str(e)) from None
    # The run's time and host are kept out of the file (byte-stable re-collection); the
    # log records them.
    print(f"collected in {time.perf_counter() - t0:.1f} s on {socket.gethostname()} at "
          f"{time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())}", file=sys.stderr)
    print(path)
    return 0
