"""A stable-baselines3 ``VecEnv`` over :class:`peda.envs.BatchedEnv` with a scalarised reward.

PGMORL trains each policy on the linear scalarisation ``w . r`` of the vector reward. SB3's
``DummyVecEnv`` steps a stack of Python wrappers per copy; this adapter steps all copies
with the batched stepper (one array call per step), auto-resets finished episodes with
fresh seeds, and reports truncation the way SB3 expects (``TimeLimit.truncated`` and
``terminal_observation``) so time-limit cuts are bootstrapped, not treated as deaths.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from peda.envs import BatchedEnv


class ScalarizedBatchedVecEnv(VecEnv):
    render_mode = None

    def __init__(self, env_id: str, num_envs: int, weight, seed: int = 0):
        self.benv = BatchedEnv(env_id, num_envs)
        self.weight = np.asarray(weight, dtype=np.float64)
        if self.weight.shape != (self.benv.reward_dim,):
            raise ValueError(f"weight {weight} does not have {self.benv.reward_dim} entries")
        obs_space = spaces.Box(-np.inf, np.inf, shape=(self.benv.obs_dim,), dtype=np.float64)
        act_space = spaces.Box(self.benv.action_low.astype(np.float32),
                               self.benv.action_high.astype(np.float32), dtype=np.float32)
        super().__init__(num_envs, obs_space, act_space)
        self._seeds = np.random.default_rng(seed)
        self._actions = None
        self._ep_vec = np.zeros((num_envs, self.benv.reward_dim))
        self._ep_len = np.zeros(num_envs, dtype=np.int64)

    def _new_seeds(self, n: int) -> np.ndarray:
        return self._seeds.integers(0, 2**31 - 1, size=n)

    def reset(self):
        self._ep_vec[:] = 0
        self._ep_len[:] = 0
        return self.benv.reset(self._new_seeds(self.num_envs))

    def step_async(self, actions):
        self._actions = np.asarray(actions)

    def step_wait(self):
        obs, vec, term, trunc, _ = self.benv.step(self._actions)
        rewards = (vec @ self.weight).astype(np.float32)
        self._ep_vec += vec
        self._ep_len += 1
        dones = term | trunc
        infos = [{} for _ in range(self.num_envs)]
        done_idx = np.flatnonzero(dones)
        for i in done_idx.tolist():
            infos[i]["terminal_observation"] = obs[i].copy()
            infos[i]["TimeLimit.truncated"] = bool(trunc[i] and not term[i])
            infos[i]["episode"] = {"r": float(self._ep_vec[i] @ self.weight),
                                   "l": int(self._ep_len[i]), "obj": self._ep_vec[i].copy()}
        if done_idx.size:
            self.benv.reset_some(done_idx, self._new_seeds(done_idx.size))
            self._ep_vec[done_idx] = 0
            self._ep_len[done_idx] = 0
            obs = self.benv.obs.copy()
        return obs, rewards, dones, infos

    def close(self):
        pass

    def get_attr(self, attr_name, indices=None):
        return [getattr(self, attr_name)] * len(self._get_indices(indices))

    def set_attr(self, attr_name, value, indices=None):
        setattr(self, attr_name, value)

    def env_method(self, method_name, *args, indices=None, **kwargs):
        raise NotImplementedError("ScalarizedBatchedVecEnv has no per-env methods")

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * len(self._get_indices(indices))

    def seed(self, seed=None):
        if seed is not None:
            self._seeds = np.random.default_rng(seed)
        return [seed] * self.num_envs
