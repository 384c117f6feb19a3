"""Many copies of one environment stepped in lockstep.

The collector and the evaluator roll out hundreds of episodes at once with one batched
policy call per step. gymnasium's vector envs refuse vector rewards and add a per-env
Python wrapper stack; here one ``MjModel`` is shared by ``n`` ``MjData`` and the
observations, objectives and terminations are computed on whole arrays with the same
functions as the single environment (:mod:`peda.envs.tasks`), so both agree exactly.
"""

from __future__ import annotations

import mujoco
import numpy as np

from peda.envs.models import build_model
from peda.envs.registry import MAX_EPISODE_STEPS, get_task
from peda.envs.tasks import RESET_NOISE, PositionReader, reset_noise

#: Roughly what one episode slot of a :class:`BatchedEnv` holds (its MuJoCo state), for the
#: memory estimate of a refused batch size (docs/faults.md).
ENV_STATE_BYTES = 450_000


class BatchedEnv:
    """``num_envs`` episodes of ``env_id`` stepped together.

    ``reset(seeds)`` starts one episode per seed (each seed gives the same initial state as
    ``make(env_id).reset(seed=seed)``); ``step(actions)`` advances every unfinished episode.
    An episode that terminated or reached ``max_episode_steps`` stays finished: it is not
    stepped again, its reward is 0 and its observation is frozen, until the next ``reset``.
    """

    def __init__(self, env_id: str, num_envs: int, max_episode_steps: int = MAX_EPISODE_STEPS,
                 reset_noise_scale: float = RESET_NOISE):
        if num_envs < 1:
            raise ValueError(f"num_envs must be >= 1, got {num_envs}")
        self.task = get_task(env_id)
        self.env_id = env_id
        self.num_envs = int(num_envs)
        self.max_episode_steps = int(max_episode_steps)
        self.reset_noise_scale = float(reset_noise_scale)
        self.model = build_model(env_id)
        self.datas = [mujoco.MjData(self.model) for _ in range(self.num_envs)]
        self.frame_skip = self.task.frame_skip
        self.dt = self.model.opt.timestep * self.frame_skip
        self.obs_dim = self.task.obs_dim
        self.act_dim = self.model.nu
        self.reward_dim = self.task.n_obj
        self.action_low = self.model.actuator_ctrlrange[:, 0].copy()
        self.action_high = self.model.actuator_ctrlrange[:, 1].copy()
        ref = mujoco.MjData(self.model)
        self._init_qpos = ref.qpos.copy()
        self._init_qvel = ref.qvel.copy()
        self.qpos = np.zeros((self.num_envs, self.model.nq))
        self.qvel = np.zeros((self.num_envs, self.model.nv))
        self._read_position = PositionReader(self.task, self.model)
        #: What the objectives' velocities difference, per env (qpos, or Ant's torso xpos).
        self.position = np.stack([self._read_position(d) for d in self.datas])
        self.obs = np.zeros((self.num_envs, self.obs_dim))
        self.steps = np.zeros(self.num_envs, dtype=np.int64)
        self.terminated = np.zeros(self.num_envs, dtype=bool)
        self.truncated = np.zeros(self.num_envs, dtype=bool)

    @property
    def done(self) -> np.ndarray:
        """Per-episode mask: terminated or cut at the time limit."""
        return self.terminated | self.truncated

    def reset(self, seeds) -> np.ndarray:
        """Start a new episode in every slot, one seed each; returns the observations."""
        seeds = np.asarray(seeds)
        if seeds.shape != (self.num_envs,):
            raise ValueError(f"reset needs {self.num_envs} seeds, got shape {seeds.shape}")
        self.reset_some(np.arange(self.num_envs), seeds)
        return self.obs.copy()

    def reset_some(self, indices, seeds) -> None:
        """Start new episodes in the slots ``indices`` only (the others are untouched)."""
        indices = np.asarray(indices, dtype=np.int64).reshape(-1)
        seeds = np.asarray(seeds).reshape(-1)
        if indices.shape != seeds.shape:
            raise ValueError("reset_some needs one seed per index")
        for i, seed in zip(indices.tolist(), seeds.tolist()):
            d = self.datas[i]
            mujoco.mj_resetData(self.model, d)
            qpos, qvel = reset_noise(self.task, self._init_qpos, self._init_qvel,
                                     np.random.default_rng(int(seed)), self.reset_noise_scale)
            d.qpos[:] = qpos
            d.qvel[:] = qvel
            mujoco.mj_forward(self.model, d)
            self.qpos[i] = d.qpos
            self.qvel[i] = d.qvel
            self.position[i] = self._read_position(d)
        self.steps[indices] = 0
        self.terminated[indices] = False
        self.truncated[indices] = False
        if indices.size:
            self.obs[indices] = self.task.observe(self.qpos[indices], self.qvel[indices])

    def step(self, actions):
        """Advance every unfinished episode by one env step.

        Returns ``(obs, rewards, terminated, truncated, active)`` where ``active`` marks the
        episodes that were stepped (rewards of the others are 0). ``actions`` has shape
        ``(num_envs, act_dim)``; rows of finished episodes are ignored.
        """
        actions = np.asarray(actions, dtype=np.float64)
        if actions.shape != (self.num_envs, self.act_dim):
            raise ValueError(f"actions must have shape {(self.num_envs, self.act_dim)}, "
                             f"got {actions.shape}")
        active = ~self.done
        idx = np.flatnonzero(active)
        clipped = np.clip(actions, self.action_low, self.action_high)
        pos_before = self.position[idx].copy()
        m, fs = self.model, self.frame_skip
        for i in idx.tolist():
            d = self.datas[i]
            d.ctrl[:] = clipped[i]
            mujoco.mj_step(m, d, nstep=fs)
            self.qpos[i] = d.qpos
            self.qvel[i] = d.qvel
            self.position[i] = self._read_position(d)
        rewards = np.zeros((self.num_envs, self.reward_dim))
        if idx.size:
            qpos, qvel = self.qpos[idx], self.qvel[idx]
            rewards[idx] = self.task.objectives(pos_before, self.position[idx], clipped[idx],
                                                self.dt)
            self.obs[idx] = self.task.observe(qpos, qvel)
            self.terminated[idx] = self.task.terminated(qpos, qvel)
            self.steps[idx] += 1
            self.truncated[idx] = ~self.terminated[idx] & (self.steps[idx] >= self.max_episode_steps)
        return self.obs.copy(), rewards, self.terminated.copy(), self.truncated.copy(), active
