"""The gymnasium environment class shared by every registered environment."""

from __future__ import annotations

import mujoco
import numpy as np
from gymnasium import spaces
from gymnasium.envs.mujoco.mujoco_env import MujocoEnv

from peda.envs.models import asset_path, build_model
from peda.envs.registry import get_task
from peda.envs.tasks import RESET_NOISE, PositionReader, reset_noise


class MOMujocoEnv(MujocoEnv):
    """A D4MORL environment: PGMORL's model and objectives on gymnasium's MuJoCo base.

    The reward is the objective vector (MO-Gymnasium convention): ``reward_space`` is a Box
    of shape ``(reward_dim,)`` and ``info["obj"]`` holds the same vector. The action is
    clipped to the actuator range before it is applied and the action cost uses the clipped
    action. The 500-step limit is added by :func:`peda.envs.make` (gymnasium's TimeLimit).
    """

    metadata = {"render_modes": ["human", "rgb_array", "depth_array"]}

    def __init__(self, env_id: str, reset_noise_scale: float = RESET_NOISE,
                 render_mode: str | None = None, **kwargs):
        self.task = get_task(env_id)
        self.env_id = env_id
        self.reset_noise_scale = float(reset_noise_scale)
        obs_space = spaces.Box(-np.inf, np.inf, shape=(self.task.obs_dim,), dtype=np.float64)
        # MujocoEnv checks a declared render_fps against dt; ours is set once dt is known.
        self.metadata = {k: v for k, v in self.metadata.items() if k != "render_fps"}
        super().__init__(asset_path(env_id), self.task.frame_skip,
                         observation_space=obs_space, render_mode=render_mode, **kwargs)
        self.metadata["render_fps"] = int(np.round(1.0 / self.dt))
        self.reward_dim = self.task.n_obj
        self.reward_space = spaces.Box(self.task.reward_low, self.task.reward_high,
                                       shape=(self.task.n_obj,), dtype=np.float64)
        self._action_low = self.action_space.low.astype(np.float64)
        self._action_high = self.action_space.high.astype(np.float64)
        self._read_position = PositionReader(self.task, self.model)

    def _initialize_simulation(self):
        model = build_model(self.env_id)
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, self.width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, self.height)
        return model, mujoco.MjData(model)

    def step(self, action):
        action = np.clip(np.asarray(action, dtype=np.float64), self._action_low, self._action_high)
        pos_before = self._read_position(self.data)
        self.do_simulation(action, self.frame_skip)
        pos_after = self._read_position(self.data)
        qpos, qvel = self.data.qpos[None], self.data.qvel[None]
        obj = self.task.objectives(pos_before[None], pos_after[None], action[None], self.dt)[0]
        terminated = bool(self.task.terminated(qpos, qvel)[0])
        obs = self.task.observe(qpos, qvel)[0]
        if self.render_mode == "human":
            self.render()
        return obs, obj, terminated, False, {"obj": obj.copy()}

    def reset_model(self):
        qpos, qvel = reset_noise(self.task, self.init_qpos, self.init_qvel, self.np_random,
                                 self.reset_noise_scale)
        self.set_state(qpos, qvel)
        return self._get_obs()

    def _get_obs(self):
        return self.task.observe(self.data.qpos[None], self.data.qvel[None])[0]
