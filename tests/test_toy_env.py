"""An environment is a plug-in (docs/tutorials/add-environment.md): one module of its own,
outside the package, named in ``PEDA_ENV_MODULES``, reaches the config check, the DAG and
the tables with no other edit. The module and its model are written to a temporary
directory; everything else is an unmodified copy of the workflow (tests/test_workflow.py's
workspace)."""

from __future__ import annotations

import os
import textwrap
from pathlib import Path

import pytest
import yaml

from tests.test_workflow import REPO, make_workspace, ws_env

TOY = "MO-Toy-v0"

#: A ball sliding on a plane, pushed by two motors: the smallest MuJoCo model with two
#: objectives that trade off (east and north).
TOY_XML = """\
<mujoco model="toy">
  <option timestep="0.01"/>
  <worldbody>
    <body name="ball" pos="0 0 0.1">
      <joint name="x" type="slide" axis="1 0 0" damping="1"/>
      <joint name="y" type="slide" axis="0 1 0" damping="1"/>
      <geom type="sphere" size="0.1" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor joint="x" ctrlrange="-1 1" gear="10"/>
    <motor joint="y" ctrlrange="-1 1" gear="10"/>
  </actuator>
</mujoco>
"""

TOY_MODULE = '''\
"""MO-Toy-v0: a ball on a plane; objectives: east and north velocity, less the effort."""

import os

import numpy as np

from peda.envs.registry import register_env
from peda.envs.tasks import Task, all_finite


def observe(qpos, qvel):
    return np.concatenate([qpos, qvel], axis=1)


def objectives(qpos0, qpos1, action, dt):
    v = (qpos1 - qpos0) / dt
    effort = 0.1 * np.sum(action**2, axis=1)
    return np.stack([v[:, 0] - effort, v[:, 1] - effort], axis=1)


def terminated(qpos, qvel):
    return ~all_finite(qpos, qvel)


def edit_model(root):
    root.find("option").set("integrator", "RK4")


register_env(
    Task("MO-Toy-v0", frame_skip=5, obs_dim=4, n_obj=2, objective_names=("east", "north"),
         observe=observe, objectives=objectives, terminated=terminated),
    label="Toy", asset=os.path.join(os.path.dirname(__file__), "toy.xml"),
    edit_model=edit_model, hv_scale=1e3, sparsity_scale=1.0,
    behavior={"steps_per_weight": 20_000},
)
'''


@pytest.fixture(scope="module")
def toy_ws(tmp_path_factory):
    """A workspace whose config names only the toy environment, with its module in a
    directory of its own and a tiny behaviour ensemble where ``collect`` reads it."""
    root = tmp_path_factory.mktemp("toy")
    plugins = root / "plugins"
    plugins.mkdir()
    (plugins / "toy_env.py").write_text(TOY_MODULE)
    (plugins / "toy.xml").write_text(TOY_XML)
    ws = make_workspace(root / "ws", envs=())
    cfg = yaml.safe_load((REPO / "config" / "smoke.yaml").read_text())
    cfg.update(envs=[TOY], methods=["bc_p"], method_params={"bc_p": {"steps": 10}})
    cfg["datasets"].update(n_traj=4, variants=[])
    cfg["eval"].update(divisions_2obj=2)
    (ws / "config" / "toy.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    # Where `collect` reads a behaviour ensemble: behavior.dir/ENV (ensemble.json,
    # policies.npz). Random policies stand in for `peda train-behavior`'s.
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(REPO)!r})
        from tests.conftest import make_tiny_ensemble
        make_tiny_ensemble("{TOY}", 3, 0, episodes=1).save("data/behavior/{TOY}")
    """)
    run_in(ws, plugins, "python", "-c", code)
    return ws, plugins


def toy_env(ws: Path, plugins: Path | None) -> dict:
    """The variables a job of ``ws`` runs with, plus the toy module when ``plugins``."""
    env = ws_env(ws)
    env.pop("PEDA_ENV_MODULES", None)
    if plugins is not None:
        env.update(PYTHONPATH=f"{ws / 'src'}{os.pathsep}{plugins}", PEDA_ENV_MODULES="toy_env")
    return env


def run_in(ws, plugins, *args, check=True, timeout=1800):
    import subprocess

    p = subprocess.run([str(a) for a in args], cwd=ws, env=toy_env(ws, plugins),
                       capture_output=True, text=True, timeout=timeout)
    if check and p.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, args))} failed ({p.returncode}):\n"
                             f"{p.stdout[-4000:]}\n{p.stderr[-4000:]}")
    return p


def test_the_config_check_knows_the_toy_environment_only_through_its_module(toy_ws):
    ws, plugins = toy_ws
    p = run_in(ws, plugins, "peda", "check-config", "--config", "config/toy.yaml")
    assert "collect" in p.stdout
    without = run_in(ws, None, "peda", "check-config", "--config", "config/toy.yaml",
                     check=False)
    assert without.returncode != 0
    err = without.stderr.strip()
    assert len(err.splitlines()) == 1, err
    assert f"config key envs[0]: '{TOY}' is not a registered environment" in err


def test_the_toy_environment_is_a_gymnasium_environment_like_the_others(toy_ws):
    ws, plugins = toy_ws
    code = textwrap.dedent(f"""
        import gymnasium as gym, numpy as np
        import peda.envs
        from peda import vocab
        from peda.envs import BatchedEnv
        assert vocab.ENV_IDS[-1] == "{TOY}" and vocab.ENV_LABELS["{TOY}"] == "Toy"
        env = gym.make("{TOY}")
        obs, _ = env.reset(seed=3)
        a = np.array([1.0, -0.5])
        obs1, r, term, trunc, info = env.step(a)
        b = BatchedEnv("{TOY}", 2)
        bobs = b.reset([3, 3])
        bobs1, br, *_ = b.step(np.stack([a, a]))
        assert np.array_equal(bobs[0], obs) and np.array_equal(br[0], r), (br, r)
        assert r.shape == (2,) and r[0] > 0 > r[1], r   # pushed east, and a little south
        print(env.spec.max_episode_steps, env.unwrapped.reward_space.shape)
    """)
    p = run_in(ws, plugins, "python", "-c", code)
    assert p.stdout.split() == ["500", "(2,)"]


def test_a_module_that_fails_to_import_is_named_and_the_others_stay_usable(toy_ws, tmp_path):
    ws, plugins = toy_ws
    (tmp_path / "broken_env.py").write_text("raise RuntimeError('no such body')\n")
    env = toy_env(ws, plugins)
    env.update(PYTHONPATH=f"{env['PYTHONPATH']}{os.pathsep}{tmp_path}",
               PEDA_ENV_MODULES="broken_env,toy_env")
    import subprocess

    p = subprocess.run(["peda", "check-config", "--config", "config/toy.yaml"], cwd=ws, env=env,
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    warnings = [line for line in p.stderr.splitlines() if "broken_env" in line]
    assert warnings == ["peda: warning: environment module skipped: broken_env: "
                        "RuntimeError: no such body"], p.stderr


def test_the_dag_has_the_toy_environments_jobs(toy_ws):
    ws, plugins = toy_ws
    p = run_in(ws, plugins, "python", "-m", "snakemake", "--profile", "profiles/smoke", "-n",
               "-p", "results/tables", "--configfile", "config/toy.yaml")
    for quality in ("expert", "amateur"):
        assert (f"peda collect --config config/toy.yaml --dataset {TOY}_4_{quality}_uniform"
                in p.stdout)
        assert (f"peda train --config config/toy.yaml --method bc_p --dataset "
                f"{TOY}_4_{quality}_uniform" in p.stdout)


@pytest.mark.slow
def test_the_tables_have_a_row_for_the_toy_environment(toy_ws):
    ws, plugins = toy_ws
    run_in(ws, plugins, "python", "-m", "snakemake", "--profile", "profiles/smoke",
           "results/tables", "--configfile", "config/toy.yaml")
    for quality in ("expert", "amateur"):
        table = (ws / "results" / "tables" / f"hv_{quality}_uniform.md").read_text()
        # The label and the row scale its registration declares, B and the method's cells.
        rows = [line for line in table.splitlines() if line.startswith("| Toy (×10^3) |")]
        assert len(rows) == 1, table
        assert len(rows[0].strip("|").split("|")) == 3, rows


@pytest.mark.parametrize("change,msg", [
    ({"n_obj": 3}, "3 objectives but 2 objective_names"),
    ({"reset_qvel": "gaussian"}, "reset_qvel must be 'uniform' or 'normal'"),
    ({"env_id": "MO-Hopper-v2"}, "'MO-Hopper-v2' is registered twice"),
])
def test_a_registration_that_cannot_work_is_refused_in_one_line(change, msg):
    import dataclasses

    from peda.envs import registry

    task = dataclasses.replace(registry.get_task("MO-Swimmer-v2"), env_id="MO-Bad-v0")
    with pytest.raises(ValueError, match=msg) as e:
        registry.register_env(dataclasses.replace(task, **change), label="Bad", asset="x.xml")
    assert len(str(e.value).splitlines()) == 1
    assert "MO-Bad-v0" not in registry.ENVS
