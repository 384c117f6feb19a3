"""Run by .ci/wheel_check.sh in a venv holding the wheel, outside the checkout:
``python wheel_check.py MINARI_ROOT CHECKOUT``. Each step is what a user of the installed
package does; the checkout is read only to compare the wheel's copies with its files."""

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

minari_root, checkout = Path(sys.argv[1]), Path(sys.argv[2])
start = time.monotonic()


def step(what: str) -> None:
    print(f"[{time.monotonic() - start:6.1f} s] {what}", flush=True)


import peda  # noqa: E402
from peda.resources import PACKAGE_DATA  # noqa: E402

# The wheel's package, not the checkout's (editable) one.
assert Path(peda.__file__).resolve().is_relative_to(Path(sys.prefix).resolve()), peda.__file__
assert not Path.cwd().resolve().is_relative_to(checkout.resolve())
step(f"peda {peda.__version__} from {Path(peda.__file__).parent}")

# The package data equals the checkout's files, file for file.
import tomllib  # noqa: E402

patterns = tomllib.loads((checkout / "pyproject.toml").read_text())["tool"]["d4morl-peda"][
    "package-files"]
wanted = sorted({p.relative_to(checkout).as_posix() for pat in patterns
                 for p in checkout.glob(pat) if p.is_file()})
shipped = sorted(p.relative_to(PACKAGE_DATA).as_posix() for p in PACKAGE_DATA.rglob("*")
                 if p.is_file())
assert shipped == wanted, (shipped, wanted)
for rel in wanted:
    assert (PACKAGE_DATA / rel).read_bytes() == (checkout / rel).read_bytes(), rel
step(f"package data: {len(wanted)} files, equal to the checkout's")

# A dataset: collected into the user cache with the packaged config and ensembles.
ENV = "MO-Swimmer-v2"
ds, env_id = peda.load_d4morl(ENV, "expert", "uniform", n_traj=2)
h5 = Path(os.environ["XDG_CACHE_HOME"]) / "d4morl-peda" / "data/d4morl" / ENV / \
    f"{ENV}_2_expert_uniform.h5"
assert h5.is_file() and ds.n_traj == 2 and env_id == ENV
step(f"load_d4morl: {h5} ({ds.n_steps} steps)")

# Every environment through gymnasium's module-prefixed id, in a process that has not
# imported the package (gymnasium imports the module named before the colon).
code = ("import sys, gymnasium as gym\n"
        "ids = sys.argv[1:]\n"
        "assert 'peda' not in sys.modules\n"
        "for i in ids:\n"
        "    env = gym.make('peda.envs:' + i)\n"
        "    env.reset(seed=0)\n"
        "    _, r, *_ = env.step(env.action_space.sample())\n"
        "    print(i, env.spec.max_episode_steps, r.shape)\n")
from peda.vocab import ENV_IDS  # noqa: E402

out = subprocess.run([sys.executable, "-c", code, *ENV_IDS], check=True, capture_output=True,
                     text=True).stdout.split("\n")
assert len([line for line in out if line]) == len(ENV_IDS) == 6, out
step(f"gymnasium.make('peda.envs:ID') for all {len(ENV_IDS)}: {', '.join(ENV_IDS)}")

# A trained policy: the console script trains BC(P) two steps; the API rolls it out.
bin_dir = Path(sys.executable).parent
rtg = Path("rtg.json")
subprocess.run([bin_dir / "peda", "fit-rtg", "--dataset", h5, "--out", rtg], check=True,
               capture_output=True)
subprocess.run([bin_dir / "peda", "train", "--method", "bc_p", "--dataset", h5, "--rtg", rtg,
                "--seed", "0", "--out", "policy", "--device", "cpu", "--threads", "1",
                "--no-progress", "--set", "steps=2"], check=True, capture_output=True)
policy = peda.load_policy("policy")
returns = peda.rollout(policy, [0.5, 0.5], episodes=2, seed=0)
assert returns.shape == (2, 2) and np.isfinite(returns).all(), returns
assert np.array_equal(returns, peda.rollout("policy", [0.5, 0.5], episodes=2, seed=0))
step(f"peda.rollout of a trained BC(P): returns {returns.tolist()}")

# The Minari export, read back in a fresh process with minari's own calls only.
from peda import minari_export  # noqa: E402

path = minari_export.export(ds, minari_root)
dataset_id = minari_export.dataset_minari_id(ds)
assert dataset_id == f"d4morl-peda/{ENV}/expert-uniform-2traj-v0", dataset_id
(minari_root / "ids.json").write_text(json.dumps([dataset_id]))
code = ("import sys, minari\n"
        "d = minari.load_dataset(sys.argv[1])\n"
        "assert 'peda' not in sys.modules\n"
        "env = d.recover_environment()\n"
        "env.reset(seed=0)\n"
        "_, r, *_ = env.step(env.action_space.sample())\n"
        "print(d.total_episodes, env.spec.id, r.shape, d.storage.metadata['requirements'])\n")
out = subprocess.run([sys.executable, "-c", code, dataset_id], check=True, capture_output=True,
                     text=True, env={**os.environ, "MINARI_DATASETS_PATH": str(minari_root)})
assert out.stdout.startswith(f"2 {ENV} (2,)"), out.stdout
step(f"minari.load_dataset + recover_environment: {out.stdout.strip()}")
