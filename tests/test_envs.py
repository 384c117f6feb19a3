"""The six environments against PGMORL's definitions (paper Appendix A), recomputed from
MuJoCo state independently of peda.envs.tasks."""

from __future__ import annotations

import gymnasium
import mujoco
import numpy as np
import pytest

import peda.envs as E
from peda.envs.models import build_model, gymnasium_asset_path

OBS_DIMS = {"MO-Ant-v2": 27, "MO-HalfCheetah-v2": 17, "MO-Hopper-v2": 11, "MO-Hopper-v3": 11,
            "MO-Swimmer-v2": 8, "MO-Walker2d-v2": 17}
DTS = {"MO-Ant-v2": 0.05, "MO-HalfCheetah-v2": 0.05, "MO-Hopper-v2": 0.01, "MO-Hopper-v3": 0.01,
       "MO-Swimmer-v2": 0.04, "MO-Walker2d-v2": 0.008}
ACTION_HIGH = {"MO-Ant-v2": [1] * 8, "MO-HalfCheetah-v2": [1] * 6, "MO-Hopper-v2": [2, 2, 4],
               "MO-Hopper-v3": [2, 2, 4], "MO-Swimmer-v2": [1, 1], "MO-Walker2d-v2": [1] * 6}


def original_position(env_id, data):
    """What the original env read for its velocities: Ant ``get_body_com("torso")``, i.e. the
    torso's ``data.xpos`` as MuJoCo leaves it; the others ``qpos``."""
    if env_id == "MO-Ant-v2":
        return data.body("torso").xpos.copy()
    return data.qpos.copy()


def expected_objectives(env_id, pos0, pos1, a, dt):
    """The objective table, written out independently of peda.envs.tasks."""
    vx = (pos1[0] - pos0[0]) / dt
    sq = float(np.sum(a * a))
    if env_id == "MO-Ant-v2":
        vy = (pos1[1] - pos0[1]) / dt
        o = 1 - 0.5 * sq
        return [vx + o, vy + o]
    if env_id == "MO-HalfCheetah-v2":
        return [min(4.0, vx) + 1, 4 - sq + 1]
    if env_id == "MO-Hopper-v2":
        o = 1 - 2e-4 * sq
        return [1.5 * vx + o, 12 * (pos1[1] - 1.25) + o]
    if env_id == "MO-Hopper-v3":
        return [1.5 * vx + 1, 12 * (pos1[1] - 1.25) + 1, 4 - sq + 1]
    if env_id == "MO-Swimmer-v2":
        return [vx, 0.3 - 0.15 * sq]
    if env_id == "MO-Walker2d-v2":
        return [vx + 1, 4 - sq + 1]
    raise AssertionError(env_id)


@pytest.mark.parametrize("env_id", E.ENV_IDS)
def test_spaces_dt_and_registration(env_id):
    env = E.make(env_id)
    u = env.unwrapped
    assert env.spec.max_episode_steps == 500
    assert env.observation_space.shape == (OBS_DIMS[env_id],)
    assert u.dt == pytest.approx(DTS[env_id], abs=1e-12)
    np.testing.assert_array_equal(env.action_space.high, ACTION_HIGH[env_id])
    np.testing.assert_array_equal(env.action_space.low, -np.array(ACTION_HIGH[env_id]))
    n_obj = 3 if env_id == "MO-Hopper-v3" else 2
    assert u.reward_dim == n_obj and u.reward_space.shape == (n_obj,)
    obs, _ = env.reset(seed=1)
    assert obs.shape == (OBS_DIMS[env_id],)
    # gymnasium.make works too once peda.envs is imported
    assert gymnasium.make(env_id).unwrapped.env_id == env_id


def test_gymnasium_makes_every_environment_by_its_module_prefixed_id_without_a_warning():
    """``gymnasium.make("peda.envs:ID")`` in a fresh interpreter that never imported the
    package (gymnasium imports the module named before the colon), then the plain ids: no
    warning at all, in particular not gymnasium's "MO-Hopper-v2 is out of date" (D4MORL's
    MO-Hopper-v3 is a different task, not a newer version). Another package's versions
    still get their warning."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    code = f"""
import sys, warnings
import gymnasium as gym
warnings.simplefilter("error")
assert "peda" not in sys.modules
for env_id in {list(E.ENV_IDS)!r}:
    env = gym.make("peda.envs:" + env_id)
    assert env.unwrapped.env_id == env_id and env.spec.max_episode_steps == 500
    assert gym.make(env_id).unwrapped.reward_dim == (3 if env_id == "MO-Hopper-v3" else 2)
gym.register("Other-v1", entry_point="peda.envs.mo_env:MOMujocoEnv")
gym.register("Other-v2", entry_point="peda.envs.mo_env:MOMujocoEnv")
try:
    gym.make("Other-v1", env_id="MO-Swimmer-v2")
except DeprecationWarning as e:
    print("warned:", "Other-v1 is out of date" in str(e))
"""
    env = {k: v for k, v in os.environ.items() if k != "PEDA_ENV_MODULES"}
    env["PYTHONPATH"] = str(Path(E.__file__).resolve().parents[2])
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                       timeout=300)
    assert p.returncode == 0, p.stderr[-3000:]
    assert p.stdout.strip() == "warned: True"


@pytest.mark.parametrize("env_id", E.ENV_IDS)
def test_objectives_recomputed_from_mujoco_state(env_id):
    env = E.make(env_id)
    u = env.unwrapped
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    high = np.array(ACTION_HIGH[env_id], dtype=float)
    for t in range(40):
        # 1.5x the range so clipping is exercised on most steps
        a = rng.uniform(-1.5 * high, 1.5 * high)
        pos0 = original_position(env_id, u.data)
        obs, r, term, trunc, info = env.step(a)
        clipped = np.clip(a, -high, high)
        np.testing.assert_array_equal(u.data.ctrl, clipped)
        exp = expected_objectives(env_id, pos0, original_position(env_id, u.data), clipped, u.dt)
        np.testing.assert_allclose(r, exp, rtol=0, atol=1e-6)
        np.testing.assert_array_equal(info["obj"], r)
        # observation from state
        qpos, qvel = u.data.qpos, u.data.qvel
        if env_id in ("MO-Ant-v2", "MO-Swimmer-v2"):
            exp_obs = np.concatenate([qpos[2:], qvel])
        elif env_id == "MO-HalfCheetah-v2":
            exp_obs = np.concatenate([qpos[1:], qvel])
        else:
            exp_obs = np.concatenate([qpos[1:], np.clip(qvel, -10, 10)])
        np.testing.assert_array_equal(obs, exp_obs)
        if term:
            break


def test_ant_objectives_recomputed_the_original_way_in_a_separate_simulation():
    """A bare MjData stepped in lockstep with the env (frame_skip x mj_step, as mujoco-py's
    do_simulation), the velocities from the torso's xpos read before and after each step (the
    original's get_body_com): the env's objectives agree to 1e-6 on every step, and they are
    NOT the qpos differences (the test could not pass with qpos)."""
    env = E.make("MO-Ant-v2")
    u = env.unwrapped
    env.reset(seed=4)
    m = build_model("MO-Ant-v2")
    d = mujoco.MjData(m)
    d.qpos[:], d.qvel[:] = u.data.qpos, u.data.qvel
    mujoco.mj_forward(m, d)
    torso = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "torso")
    rng = np.random.default_rng(1)
    dt = m.opt.timestep * 5
    max_qpos_gap = 0.0
    for t in range(120):
        a = rng.uniform(-1.2, 1.2, 8)
        x0, q0 = d.xpos[torso, :2].copy(), d.qpos[:2].copy()
        d.ctrl[:] = np.clip(a, -1, 1)
        for _ in range(5):
            mujoco.mj_step(m, d)
        o = 1 - 0.5 * np.sum(d.ctrl**2)
        exp = (d.xpos[torso, :2] - x0) / dt + o
        _, r, term, _, _ = env.step(a)
        np.testing.assert_allclose(r, exp, rtol=0, atol=1e-6, err_msg=f"step {t}")
        max_qpos_gap = max(max_qpos_gap, np.abs((d.qpos[:2] - q0) / dt + o - r).max())
        assert not term
    assert max_qpos_gap > 1e-3


def _step_from(env_id, qpos_edit):
    env = E.make(env_id)
    u = env.unwrapped
    env.reset(seed=0)
    qpos = u.data.qpos.copy()
    qpos_edit(qpos)
    u.set_state(qpos, u.data.qvel.copy())
    return env.step(np.zeros(env.action_space.shape))[2]


@pytest.mark.parametrize("env_id", ["MO-Hopper-v2", "MO-Hopper-v3"])
def test_hopper_termination(env_id):
    assert _step_from(env_id, lambda q: q.__setitem__(1, 0.3))  # fell: z <= 0.4
    for j in (2, 3, 4, 5):  # any of torso/thigh/leg/foot beyond 90 degrees
        assert _step_from(env_id, lambda q, j=j: q.__setitem__(j, 1.7))
    assert not _step_from(env_id, lambda q: None)


def test_walker_termination():
    assert _step_from("MO-Walker2d-v2", lambda q: q.__setitem__(1, 0.7))
    assert _step_from("MO-Walker2d-v2", lambda q: q.__setitem__(1, 2.1))
    assert _step_from("MO-Walker2d-v2", lambda q: q.__setitem__(2, 1.2))
    assert _step_from("MO-Walker2d-v2", lambda q: q.__setitem__(2, -1.2))
    assert not _step_from("MO-Walker2d-v2", lambda q: None)


def test_halfcheetah_flip_termination():
    assert _step_from("MO-HalfCheetah-v2", lambda q: q.__setitem__(2, np.deg2rad(60)))
    assert _step_from("MO-HalfCheetah-v2", lambda q: q.__setitem__(2, -np.deg2rad(60)))
    assert not _step_from("MO-HalfCheetah-v2", lambda q: q.__setitem__(2, np.deg2rad(30)))


@pytest.mark.parametrize("env_id", ["MO-Ant-v2", "MO-Swimmer-v2"])
def test_no_early_termination_for_ant_and_swimmer(env_id):
    env = E.make(env_id)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    # Ant on its back, far from healthy heights, still does not terminate (no height check)
    if env_id == "MO-Ant-v2":
        u = env.unwrapped
        q = u.data.qpos.copy()
        q[2] = 0.2
        u.set_state(q, u.data.qvel.copy())
    for _ in range(50):
        assert not env.step(rng.uniform(-1, 1, env.action_space.shape))[2]


def test_time_limit_truncates_at_500():
    env = E.make("MO-Swimmer-v2")
    env.reset(seed=0)
    for t in range(500):
        _, _, term, trunc, _ = env.step(np.zeros(2))
        assert not term
        assert trunc == (t == 499)


@pytest.mark.parametrize("env_id", E.ENV_IDS)
def test_reset_noise(env_id):
    env = E.make(env_id)
    u = env.unwrapped
    dq, dv = [], []
    for seed in range(20):
        env.reset(seed=seed)
        dq.append(u.data.qpos - u.init_qpos)
        dv.append(u.data.qvel - u.init_qvel)
    dq, dv = np.array(dq), np.array(dv)
    assert np.abs(dq).max() <= 1e-3 and np.abs(dq).max() > 5e-4
    if env_id.startswith("MO-Hopper"):
        assert (u.init_qpos[1] == 1.25) and np.all(dq[:, 1] == 0.0)
    if env_id in ("MO-Ant-v2", "MO-HalfCheetah-v2"):
        # c * N(0, 1): unbounded by c, standard deviation c
        assert np.abs(dv).max() > 1e-3
        assert np.std(dv) == pytest.approx(1e-3, rel=0.2)
    else:
        assert np.abs(dv).max() <= 1e-3
    # same seed, same start
    o1, _ = env.reset(seed=7)
    o2, _ = env.reset(seed=7)
    np.testing.assert_array_equal(o1, o2)


def _gym_model(asset):
    return mujoco.MjModel.from_xml_path(gymnasium_asset_path(asset))


def _joint_dof(m, name):
    return m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)]


def test_hopper_model_parameters():
    m = build_model("MO-Hopper-v2")
    for name in ("thigh_joint", "leg_joint", "foot_joint"):
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        assert m.dof_damping[m.jnt_dofadr[jid]] == 40
        assert not m.jnt_limited[jid]
    np.testing.assert_array_equal(m.actuator_ctrlrange, [[-2, 2], [-2, 2], [-4, 4]])
    np.testing.assert_array_equal(m.actuator_gear[:, 0], [200, 200, 300])
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4
    assert m.opt.timestep == 0.002


def test_walker_model_parameters():
    m, g = build_model("MO-Walker2d-v2"), _gym_model("walker2d.xml")
    for name in ("thigh_joint", "leg_joint", "foot_joint", "thigh_left_joint", "leg_left_joint",
                 "foot_left_joint"):
        assert m.dof_damping[_joint_dof(m, name)] == 3.0
    for name in ("rootx", "rootz", "rooty"):
        assert m.dof_damping[_joint_dof(m, name)] == 0.0
    np.testing.assert_allclose(m.body_mass[1:], 1.5 * g.body_mass[1:], rtol=1e-12)
    fr = {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, i): m.geom_friction[i, 0]
          for i in range(m.ngeom)}
    assert fr["foot_geom"] == 0.9 and fr["foot_left_geom"] == 1.9
    assert m.opt.timestep == 0.002


def test_ant_swimmer_cheetah_model_parameters():
    ant = build_model("MO-Ant-v2")
    np.testing.assert_array_equal(ant.actuator_gear[:, 0], [100] * 8)
    sw = build_model("MO-Swimmer-v2")
    np.testing.assert_array_equal(sw.actuator_gear[:, 0], [300, 300])
    assert (sw.geom_contype == 0).all() and (sw.geom_conaffinity == 0).all()
    hc, g = build_model("MO-HalfCheetah-v2"), _gym_model("half_cheetah.xml")
    for attr in ("body_mass", "body_inertia", "dof_damping", "actuator_gear", "geom_friction",
                 "jnt_range", "actuator_ctrlrange"):
        np.testing.assert_array_equal(getattr(hc, attr), getattr(g, attr), err_msg=attr)


@pytest.mark.parametrize("env_id", E.ENV_IDS)
def test_batched_matches_single_env(env_id):
    n, steps = 3, 60
    seeds = [11, 12, 13]
    benv = E.BatchedEnv(env_id, n)
    bobs = benv.reset(seeds)
    envs = [E.make(env_id) for _ in range(n)]
    sobs = [e.reset(seed=s)[0] for e, s in zip(envs, seeds)]
    np.testing.assert_array_equal(bobs, np.stack(sobs))
    rng = np.random.default_rng(5)
    high = envs[0].action_space.high
    finished = np.zeros(n, bool)
    for t in range(steps):
        a = rng.uniform(-1.2 * high, 1.2 * high, size=(n, len(high)))
        bobs, br, bterm, btrunc, active = benv.step(a)
        np.testing.assert_array_equal(active, ~finished)
        for i, e in enumerate(envs):
            if finished[i]:
                assert (br[i] == 0).all()
                continue
            o, r, term, trunc, _ = e.step(a[i])
            np.testing.assert_array_equal(bobs[i], o)
            np.testing.assert_array_equal(br[i], r)
            assert bterm[i] == term
            finished[i] = term or trunc


def test_batched_finished_stay_finished_and_time_limit():
    benv = E.BatchedEnv("MO-Hopper-v2", 2, max_episode_steps=5)
    benv.reset([0, 1])
    benv.qpos  # noqa: B018 - state is exposed for inspection
    for t in range(7):
        obs, r, term, trunc, active = benv.step(np.zeros((2, 3)))
        if t < 5:
            assert active.all()
        else:
            assert not active.any() and (r == 0).all()
    assert benv.truncated.all() and not benv.terminated.any()
    assert (benv.steps == 5).all()
    benv.reset_some([1], [3])
    assert list(benv.done) == [True, False]


def test_bad_input_errors():
    with pytest.raises(E.UnknownEnvError, match="unknown environment 'MO-Foo-v0'"):
        E.make("MO-Foo-v0")
    with pytest.raises(E.UnknownEnvError, match="MO-Hopper-v2"):
        E.BatchedEnv("Hopper-v5", 2)
    benv = E.BatchedEnv("MO-Swimmer-v2", 2)
    with pytest.raises(ValueError, match="2 seeds"):
        benv.reset([1, 2, 3])
    benv.reset([1, 2])
    with pytest.raises(ValueError, match="actions must have shape"):
        benv.step(np.zeros((2, 5)))
