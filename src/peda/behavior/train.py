"""Training a PGMORL-style PPO ensemble for one environment (docs/behavior.md).

For each weight of a grid on the simplex (2 objectives: w1 = 0, 0.2, ..., 1; 3 objectives:
the step-0.25 lattice, 15 weights) one PPO policy (stable-baselines3, 64-64 tanh MLP,
observation and reward normalisation) is trained on the scalar reward ``w . r``. Weights
are trained from the middle of the simplex outwards and each one after the first starts
from its nearest trained neighbour (PGMORL's warm start). Every ``snapshot_every`` env
steps the current policy is copied into an *archive* and evaluated (5 episodes, reset
noise, deterministic action); the non-dominated archive members form the ensemble.

Choice: one scalar value head (SB3's) on the normalised scalarised reward, not PGMORL's
vector value head: with a fixed weight per run the scalar critic is the same estimator, and
it keeps the trainer a stock SB3 PPO.

An environment may add extra runs (``extra_runs``: a few weights with other settings,
trained after the grid run in ``WORK/ENV@NAME``); the ensemble is the non-dominated set of
the pooled archives.

Everything is resumable: the work directory holds, per weight, the latest checkpoint
(policy + optimizer state via ``torch.save``/``weights_only`` load, normalisation statistics)
and the archive; rerunning the same command continues where it stopped.
"""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path

import numpy as np

from peda.behavior.ensemble import Ensemble, pareto_thin
# The settings live in peda.behavior.settings; re-exported for the trainer's users.
from peda.behavior.settings import (RUN_SEPARATOR, BehaviorConfig, env_settings,  # noqa: F401
                                    extra_runs)
from peda.envs import BatchedEnv, get_task
from peda.metrics import pareto_mask
from peda.provenance import provenance, read_json, write_bytes_atomic, write_json_atomic

def training_order(weights: np.ndarray, start=None) -> list[tuple[int, int | None]]:
    """``(weight index, warm-start parent index or None)``, growing out from ``start``.

    The first weight is the one closest to ``start`` (default: the simplex centre); each
    next weight is the untrained one closest to any trained weight, warm-started from that
    trained neighbour.
    """
    centre = np.full(weights.shape[1], 1.0 / weights.shape[1]) if start is None \
        else np.asarray(start, dtype=np.float64)
    first = int(np.argmin(((weights - centre) ** 2).sum(1)))
    order, done = [(first, None)], [first]
    todo = [i for i in range(len(weights)) if i != first]
    while todo:
        d = ((weights[todo][:, None] - weights[done][None]) ** 2).sum(-1)
        k, j = np.unravel_index(np.argmin(d), d.shape)
        order.append((todo[k], done[j]))
        done.append(todo.pop(k))
    return order


# --- policy parameters <-> numpy ---------------------------------------------------------
def policy_arrays(model, vec_normalize) -> dict[str, np.ndarray]:
    """The deterministic actor of an SB3 PPO model as numpy arrays (float32 weights)."""
    linears = [m for m in model.policy.mlp_extractor.policy_net if hasattr(m, "weight")]
    linears.append(model.policy.action_net)
    out = {}
    for k, lin in enumerate(linears):
        out[f"layer{k}.weight"] = lin.weight.detach().cpu().numpy().astype(np.float32).copy()
        out[f"layer{k}.bias"] = lin.bias.detach().cpu().numpy().astype(np.float32).copy()
    out["obs_mean"] = vec_normalize.obs_rms.mean.astype(np.float64).copy()
    out["obs_var"] = vec_normalize.obs_rms.var.astype(np.float64).copy()
    return out


def ensemble_from_arrays(env_id: str, items: list[dict], G=None, G_std=None, records=None,
                         meta=None) -> Ensemble:
    from peda.envs.models import build_model

    n_layers = sum(1 for k in items[0] if k.endswith(".weight"))
    layers = [(np.stack([it[f"layer{k}.weight"] for it in items]),
               np.stack([it[f"layer{k}.bias"] for it in items])) for k in range(n_layers)]
    n_obj = get_task(env_id).n_obj
    G = np.zeros((len(items), n_obj)) if G is None else np.asarray(G)
    G_std = np.zeros_like(G) if G_std is None else np.asarray(G_std)
    m = build_model(env_id)
    return Ensemble(env_id, layers, np.stack([it["obs_mean"] for it in items]),
                    np.stack([it["obs_var"] for it in items]), G, G_std, records or [], meta or {},
                    action_low=m.actuator_ctrlrange[:, 0].copy(),
                    action_high=m.actuator_ctrlrange[:, 1].copy())


EVAL_SEED = 10_000


def evaluate_episodes(ens: Ensemble, episodes: int = 5, seed: int = EVAL_SEED,
                      progress: bool = False) -> np.ndarray:
    """Undiscounted return vectors ``(P, episodes, n_obj)`` of every policy of ``ens``.

    All policies x episodes run in lockstep in one :class:`BatchedEnv`; episode ``e`` of
    every policy uses reset seed ``seed + e`` (common random numbers across policies). The
    ensemble acts row by row, so the result does not depend on the batch.
    """
    P = ens.n_policies
    env = BatchedEnv(ens.env_id, P * episodes)
    ids = np.repeat(np.arange(P), episodes)
    obs = env.reset(np.tile(seed + np.arange(episodes), P))
    returns = np.zeros((P * episodes, ens.n_obj))
    steps = range(env.max_episode_steps)
    if progress:
        from tqdm import tqdm

        steps = tqdm(steps, desc=f"evaluate {P} policies", leave=False)
    for _ in steps:
        if env.done.all():
            break
        obs, r, *_ = env.step(ens.act(obs, ids))
        returns += r
    return returns.reshape(P, episodes, ens.n_obj)


def evaluate_policies(ens: Ensemble, episodes: int = 5, seed: int = EVAL_SEED,
                      progress: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Mean and std over episodes of :func:`evaluate_episodes`."""
    R = evaluate_episodes(ens, episodes, seed, progress)
    return R.mean(axis=1), R.std(axis=1)


# --- the trainer -------------------------------------------------------------------------
def run_dir_name(env_id: str, run: str | None = None) -> str:
    """Work-directory name of an environment's main run (``ENV``) or extra run (``ENV@RUN``)."""
    return env_id if run is None else f"{env_id}{RUN_SEPARATOR}{run}"


def extra_run_states(env_id: str, work_root: str | Path, log=None) -> dict[str, dict]:
    """Training states of the env's extra runs (``extra_runs``) present under ``work_root``.

    ``log``, if given, is told about each declared run that has no state yet.
    """
    out = {}
    for run in extra_runs(env_id):
        path = Path(work_root) / run_dir_name(env_id, run) / "state.json"
        if path.exists():
            out[run] = read_json(path, "behaviour training state")
        elif log is not None:
            log(f"[{env_id}] extra run {run!r} not trained ({path} missing): left out of the "
                f"ensemble")
    return out


def work_archive(work_dir: str | Path) -> Path:
    """The one-file form of a work directory, beside it: ``data/behavior_train`` ships as
    ``data/behavior_train.tar.gz`` (the training state of the shipped ensembles)."""
    work = Path(work_dir)
    return work.with_name(work.name + ".tar.gz")


def unpack_work_dir(work_dir: str | Path) -> Path:
    """``work_dir``, first unpacked from its :func:`work_archive` where the directory does
    not exist and the archive does: training then resumes from, and the report reads, the
    shipped state. An existing directory is the state itself and is never overwritten."""
    import shutil
    import tarfile
    import tempfile

    work = Path(work_dir)
    archive = work_archive(work)
    if work.exists() or not archive.is_file():
        return work
    work.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{work.name}.", suffix=".tmp", dir=work.parent))
    try:
        try:
            with tarfile.open(archive, "r:gz") as tar:
                tar.extractall(tmp, filter="data")
        except (tarfile.TarError, EOFError, OSError) as e:
            raise ValueError(f"{archive}: not a readable behaviour work archive ({e})") from None
        try:
            tmp.rename(work)
        except OSError:
            if not work.is_dir():   # not another process that unpacked it first
                raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return work


def pack_work_dir(work_dir: str | Path) -> Path:
    """Write :func:`work_archive` from ``work_dir`` (every file but temporaries), the same
    bytes for the same files: sorted names, no times, owners or modes of this machine."""
    import gzip
    import io
    import tarfile

    work = Path(work_dir)
    if not work.is_dir():
        raise FileNotFoundError(f"behaviour work directory not found: {work}")
    buf = io.BytesIO()
    with gzip.GzipFile(filename="", mode="wb", fileobj=buf, mtime=0) as gz, \
            tarfile.open(fileobj=gz, mode="w", format=tarfile.USTAR_FORMAT) as tar:
        for path in sorted(p for p in work.rglob("*") if p.is_file()):
            if path.name.endswith(".tmp"):
                continue
            info = tarfile.TarInfo(path.relative_to(work).as_posix())
            info.size, info.mode = path.stat().st_size, 0o644
            with open(path, "rb") as f:
                tar.addfile(info, f)
    return write_bytes_atomic(work_archive(work), buf.getvalue())


class BehaviorTrainer:
    """Resumable training of one environment's ensemble (see module docstring)."""

    def __init__(self, cfg: BehaviorConfig, work_dir: str | Path, out_dir: str | Path,
                 log=print, run: str | None = None):
        self.cfg = cfg
        self.run = run
        self.work_root = unpack_work_dir(work_dir)
        self.work = self.work_root / run_dir_name(cfg.env_id, run)
        self.out = Path(out_dir) / cfg.env_id
        self.weights = cfg.weight_grid()
        self.log = log
        self.work.mkdir(parents=True, exist_ok=True)
        self.state_path = self.work / "state.json"
        self.state = self._load_state()

    def _load_state(self) -> dict:
        if self.state_path.exists():
            state = read_json(self.state_path, "behaviour training state")
            # A larger budget extends a run; anything else would mix incompatible policies.
            # snapshot_every only sets how often the archive copies the policy, not how PPO
            # trains (learn() runs whole rollouts and keeps its env state across calls).
            extendable = {"steps_per_weight", "round_steps", "snapshot_every", "max_policies",
                          "torch_threads"}
            current = self._config_json()
            old = {k: v for k, v in state["config"].items() if k not in extendable}
            new = {k: v for k, v in current.items() if k not in extendable}
            if old != new:
                raise ValueError(f"{self.state_path} was written with another config; use a new "
                                 f"--work-dir or delete it to start over")
            return state
        return {"config": self._config_json(), "weights": {}, "archive": [], "wall_s": 0.0}

    def _config_json(self) -> dict:
        d = dataclasses.asdict(self.cfg)
        d["hidden"] = list(d["hidden"])
        d["weights"] = self.weights.tolist()
        return d

    def _save_state(self):
        write_json_atomic(self.state_path, self.state)

    def _make_model(self, widx: int):
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.logger import Logger
        from stable_baselines3.common.vec_env import VecNormalize

        from peda.behavior.vecenv import ScalarizedBatchedVecEnv

        cfg = self.cfg
        torch.set_num_threads(cfg.torch_threads)
        venv = ScalarizedBatchedVecEnv(cfg.env_id, cfg.n_envs, self.weights[widx],
                                       seed=cfg.seed * 1000 + widx)
        venv = VecNormalize(venv, norm_obs=True, norm_reward=cfg.norm_reward, clip_obs=10.0,
                            gamma=cfg.gamma)
        model = PPO(
            "MlpPolicy", venv, learning_rate=cfg.learning_rate, n_steps=cfg.n_steps,
            batch_size=cfg.batch_size, n_epochs=cfg.n_epochs, gamma=cfg.gamma,
            gae_lambda=cfg.gae_lambda, clip_range=cfg.clip_range, ent_coef=cfg.ent_coef,
            max_grad_norm=cfg.max_grad_norm, vf_coef=cfg.vf_coef, seed=cfg.seed * 1000 + widx,
            device="cpu", verbose=0,
            policy_kwargs=dict(net_arch=dict(pi=list(cfg.hidden), vf=list(cfg.hidden)),
                               activation_fn=torch.nn.Tanh, log_std_init=cfg.log_std_init),
        )
        # A logger of our own with no outputs: without one, every learn() call makes SB3
        # create an empty folder TMPDIR/SB3-<timestamp> (its default logger's directory).
        model.set_logger(Logger(folder=None, output_formats=[]))
        return model, venv

    def _ckpt_path(self, widx: int) -> Path:
        return self.work / f"w{widx:02d}" / "checkpoint.pt"

    def _save_ckpt(self, widx: int, model, venv, steps: int):
        import io

        import torch

        buf = io.BytesIO()
        torch.save({
            "policy": model.policy.state_dict(),
            "optimizer": model.policy.optimizer.state_dict(),
            "obs_mean": torch.from_numpy(venv.obs_rms.mean.copy()),
            "obs_var": torch.from_numpy(venv.obs_rms.var.copy()),
            "obs_count": float(venv.obs_rms.count),
            "ret_mean": torch.from_numpy(np.atleast_1d(venv.ret_rms.mean).copy()),
            "ret_var": torch.from_numpy(np.atleast_1d(venv.ret_rms.var).copy()),
            "ret_count": float(venv.ret_rms.count),
            "steps": int(steps),
        }, buf)
        from peda.provenance import write_bytes_atomic

        write_bytes_atomic(self._ckpt_path(widx), buf.getvalue())

    def _load_ckpt(self, path: Path, model, venv, with_optimizer: bool) -> int:
        import torch

        ck = torch.load(path, map_location="cpu", weights_only=True)
        model.policy.load_state_dict(ck["policy"])
        if with_optimizer:
            model.policy.optimizer.load_state_dict(ck["optimizer"])
        venv.obs_rms.mean = ck["obs_mean"].numpy().copy()
        venv.obs_rms.var = ck["obs_var"].numpy().copy()
        venv.obs_rms.count = ck["obs_count"]
        venv.ret_rms.mean = ck["ret_mean"].numpy().reshape(venv.ret_rms.mean.shape).copy()
        venv.ret_rms.var = ck["ret_var"].numpy().reshape(venv.ret_rms.var.shape).copy()
        venv.ret_rms.count = ck["ret_count"]
        return int(ck["steps"])

    def _snapshot(self, widx: int, steps: int, model, venv):
        import io

        from peda.provenance import write_bytes_atomic

        arrays = policy_arrays(model, venv)
        ens = ensemble_from_arrays(self.cfg.env_id, [arrays])
        G, G_std = evaluate_policies(ens, self.cfg.eval_episodes)
        name = f"w{widx:02d}/snap_{steps:09d}.npz"
        path = self.work / name
        buf = io.BytesIO()
        np.savez_compressed(buf, **arrays)
        write_bytes_atomic(path, buf.getvalue())  # a stopped run leaves no partial file
        self.state["archive"].append({"file": name, "weight_index": widx,
                                      "weight": self.weights[widx].tolist(), "steps": steps,
                                      "G": G[0].tolist(), "G_std": G_std[0].tolist()})
        return G[0]

    def train(self, progress: bool = True, build: bool = True) -> None:
        """Train every weight to ``steps_per_weight`` in rounds of ``round_steps``.

        Rounds keep the whole front growing together: after round 1 every weight has a
        policy (so an interrupted run still yields an ensemble spanning the front) and later
        rounds refine all of them.
        """
        cfg = self.cfg
        order = training_order(self.weights, cfg.start_weight)
        if cfg.init_from is not None:
            parents = self.cross_env_parents()
            order = [(widx, parents[widx]) for widx, _ in order]
        round_steps = cfg.round_steps or cfg.steps_per_weight
        target = 0
        while target < cfg.steps_per_weight:
            target = min(target + round_steps, cfg.steps_per_weight)
            for widx, parent in order:
                self._train_weight(widx, parent, target, progress)
        if build:
            self.build_ensemble()

    def cross_env_parents(self) -> dict[int, str]:
        """Warm-start source per weight when ``init_from`` names a sibling environment.

        Each trained policy of the source (its latest checkpoint) is evaluated on this
        environment, and weight ``w`` starts from the one with the largest ``w . G``: the
        best-scoring starting point for its own scalarisation, whatever the source's
        objectives were. Returns ``{weight index: "SOURCE_ENV/wNN"}``; the choice is stored
        in the state so a resumed run never re-picks.
        """
        cfg, src = self.cfg, self.work.parent / self.cfg.init_from
        chosen = self.state.setdefault("cross_env_parents", {})
        if len(chosen) == len(self.weights):
            return {int(k): v for k, v in chosen.items()}
        src_state_path = src / "state.json"
        if not src_state_path.exists():
            raise FileNotFoundError(f"init_from={cfg.init_from!r}: no trained work directory "
                                    f"{src_state_path}; train {cfg.init_from} first")
        src_state = read_json(src_state_path, "behaviour training state")
        latest: dict[int, dict] = {}
        for a in src_state["archive"]:
            if a["steps"] >= latest.get(a["weight_index"], {"steps": -1})["steps"]:
                latest[a["weight_index"]] = a
        if not latest:
            raise RuntimeError(f"init_from={cfg.init_from!r}: {src} has no archived policies")
        names, items = [], []
        for widx, a in sorted(latest.items()):
            with np.load(src / a["file"], allow_pickle=False) as z:
                items.append({k: z[k] for k in z.files})
            names.append(f"{cfg.init_from}/w{widx:02d}")
        if items[0]["obs_mean"].shape[0] != get_task(cfg.env_id).obs_dim:
            raise ValueError(f"init_from={cfg.init_from!r} has another observation space "
                             f"than {cfg.env_id}")
        G, _ = evaluate_policies(ensemble_from_arrays(cfg.env_id, items), cfg.eval_episodes)
        for widx in range(len(self.weights)):
            best = int(np.argmax(G @ self.weights[widx]))
            chosen[str(widx)] = names[best]
            self.log(f"[{cfg.env_id}] weight {widx} {np.round(self.weights[widx], 3).tolist()}: "
                     f"warm start from {names[best]} (G here {np.round(G[best], 1).tolist()})")
        self._save_state()
        return {int(k): v for k, v in chosen.items()}

    def _train_weight(self, widx: int, parent: int | str | None, target: int,
                      progress: bool) -> None:
        cfg = self.cfg
        wstate = self.state["weights"].setdefault(str(widx), {"steps": 0, "parent": parent})
        if wstate["steps"] >= target:
            return
        model, venv = self._make_model(widx)
        ck = self._ckpt_path(widx)
        if ck.exists():
            steps = self._load_ckpt(ck, model, venv, with_optimizer=True)
        else:
            steps = 0
            if isinstance(parent, str):  # another environment's policy (init_from)
                self._load_ckpt(self.work.parent / parent / "checkpoint.pt", model, venv,
                                with_optimizer=False)
                # The source's return statistics describe another reward: start them afresh.
                venv.ret_rms = type(venv.ret_rms)(shape=venv.ret_rms.mean.shape)
            elif parent is not None:
                self._load_ckpt(self._ckpt_path(parent), model, venv, with_optimizer=False)
            ck.parent.mkdir(parents=True, exist_ok=True)
        model.num_timesteps = steps
        w = np.round(self.weights[widx], 3).tolist()
        self.log(f"[{cfg.env_id}] weight {widx} {w}: {steps} -> {target} steps "
                 f"(warm start: {parent})")
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=target, initial=steps, unit="step", desc=f"{cfg.env_id} w={w}",
                       mininterval=5.0)
        while steps < target:
            t0 = time.time()
            chunk = min(cfg.snapshot_every, target - steps)
            model.learn(chunk, reset_num_timesteps=False, progress_bar=False)
            steps = int(model.num_timesteps)
            G = self._snapshot(widx, steps, model, venv)
            self._save_ckpt(widx, model, venv, steps)
            wstate["steps"] = steps
            self.state["wall_s"] += time.time() - t0
            self._save_state()
            if bar is not None:
                bar.update(steps - bar.n)
                bar.set_postfix(G=np.round(G, 1).tolist())
            else:
                self.log(f"[{cfg.env_id}] weight {widx} {w}: {steps} steps, G={np.round(G, 1).tolist()}")
        if bar is not None:
            bar.close()

    def build_ensemble(self) -> Ensemble:
        """Keep the non-dominated archive members (thinned to ``max_policies``) and ship them.

        Called on the main run, the archive is its own plus those of the env's trained extra
        runs (``extra_runs``). The candidates are re-evaluated together (same seeds,
        row-independent acting) and filtered again, so the shipped G and per-episode returns
        are exactly what a replay of the shipped files gives.
        """
        if self.run is not None:
            raise ValueError(f"build the ensemble from the main run of {self.cfg.env_id}, "
                             f"not from its extra run {self.run!r}")
        runs = {None: self.state, **extra_run_states(self.cfg.env_id, self.work_root, self.log)}
        archive = [(run, a) for run, state in runs.items() for a in state["archive"]]
        if not archive:
            raise RuntimeError(f"no archived policies in {self.work}")
        G_arch = np.array([a["G"] for _, a in archive])
        cand = np.flatnonzero(pareto_mask(G_arch))
        cand = cand[pareto_thin(G_arch[cand], self.cfg.max_policies)]
        items = []
        for i in cand.tolist():
            run, a = archive[i]
            path = self.work_root / run_dir_name(self.cfg.env_id, run) / a["file"]
            with np.load(path, allow_pickle=False) as z:
                items.append({k: z[k] for k in z.files})
        R = evaluate_episodes(ensemble_from_arrays(self.cfg.env_id, items), self.cfg.eval_episodes)
        G, G_std = R.mean(axis=1), R.std(axis=1)
        nd = np.flatnonzero(pareto_mask(G))
        records = []
        for j, k in enumerate(nd.tolist()):
            run, a = archive[int(cand[k])]
            records.append({"id": j, "weight": a["weight"], "G": G[k].tolist(),
                            "G_std": G_std[k].tolist(), "train_steps": a["steps"],
                            "weight_index": a["weight_index"], "run": run or "main",
                            "archive_file": a["file"],
                            "obs_norm": "running mean/var of the training run (policies.npz)"})

        def steps_of(state):
            return int(sum(w["steps"] for w in state["weights"].values()))

        def finished(state, steps_per_weight, n_weights):
            return (len(state["weights"]) == n_weights
                    and all(v["steps"] >= steps_per_weight for v in state["weights"].values()))

        complete = (finished(self.state, self.cfg.steps_per_weight, len(self.weights))
                    and len(runs) == len(extra_runs(self.cfg.env_id)) + 1
                    and all(finished(st, st["config"]["steps_per_weight"],
                                     len(st["config"]["weights"]))
                            for run, st in runs.items() if run is not None))
        meta = {
            "n_archived": len(archive),
            "n_nondominated_archive": int(pareto_mask(G_arch).sum()),
            "eval_seed": EVAL_SEED, "eval_episodes": self.cfg.eval_episodes,
            "total_env_steps": sum(steps_of(st) for st in runs.values()),
            "steps_per_weight": {str(k): v["steps"] for k, v in sorted(self.state["weights"].items())},
            "training_wall_s": round(sum(st["wall_s"] for st in runs.values()), 1),
            "complete": complete,
            "config": self._config_json(),
            "provenance": provenance(),
        }
        if len(runs) > 1:
            meta["extra_runs"] = {
                run: {"config": st["config"], "n_archived": len(st["archive"]),
                      "total_env_steps": steps_of(st), "training_wall_s": round(st["wall_s"], 1),
                      "steps_per_weight": {k: v["steps"] for k, v in sorted(st["weights"].items())},
                      "policies_shipped": sum(r["run"] == run for r in records)}
                for run, st in runs.items() if run is not None}
        ens = ensemble_from_arrays(self.cfg.env_id, [items[k] for k in nd], G[nd], G_std[nd],
                                   records, meta)
        ens.G_episodes = R[nd]
        ens.save(self.out)
        self.log(f"[{self.cfg.env_id}] ensemble: {ens.n_policies} policies "
                 f"({len(archive)} archived in {len(runs)} run(s), {meta['total_env_steps']} "
                 f"env steps) -> {self.out}")
        return ens


def main_trainer(env_id: str, work_dir: str | Path, out_dir: str | Path, log=print,
                 max_policies: int | None = None) -> BehaviorTrainer:
    """The trainer of an environment's main run, with the config it was trained with.

    Used to build the ensemble after an extra run: the main run's stored config (whatever
    flags it was trained with) is the one that matches its state.
    """
    path = unpack_work_dir(work_dir) / env_id / "state.json"
    if not path.exists():
        cfg = BehaviorConfig.for_env(env_id, max_policies=max_policies)
        return BehaviorTrainer(cfg, work_dir, out_dir, log)
    stored = dict(read_json(path, "behaviour training state")["config"])
    unknown = sorted(set(stored) - {f.name for f in dataclasses.fields(BehaviorConfig)})
    if unknown:
        raise ValueError(f"{path}: config key {unknown[0]!r} is not a behaviour setting of this "
                         f"peda; use a new --work-dir or delete it to start over")
    stored["hidden"] = tuple(stored["hidden"])
    if max_policies is not None:
        stored["max_policies"] = max_policies
    return BehaviorTrainer(BehaviorConfig(**stored), work_dir, out_dir, log)
