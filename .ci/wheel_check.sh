#!/usr/bin/env bash
# CI: the wheel as a researcher installs it. Builds it from the checkout's files, installs
# it into a fresh venv outside the checkout and runs .ci/wheel_check.py there (a dataset,
# the six environments, a trained policy through peda.rollout, a Minari export read back
# with minari.load_dataset and recover_environment); then reads that export in a second
# venv that has minari but not this package, where recover_environment must name it.
# The first venv reuses the installed dependencies (--system-site-packages); the checks
# assert that the package imported is the wheel's, not the checkout's editable install.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
unset PYTHONPATH
export PIP_DISABLE_PIP_VERSION_CHECK=1

# The tracked and untracked-but-not-ignored files only: no stale build/ output in the wheel.
mkdir "$work/src"
(cd "$repo" && git ls-files -z --cached --others --exclude-standard \
   | xargs -0 -I{} find {} -maxdepth 0 -type f -print0 | tar --null -T - -cf -) \
  | tar -xf - -C "$work/src"
# --no-build-isolation: setuptools is already installed, nothing is downloaded to build.
python -m pip wheel -q --no-deps --no-build-isolation "$work/src" -w "$work/dist"
wheel="$(ls "$work"/dist/*.whl)"
echo "wheel: $(basename "$wheel") ($(du -h "$wheel" | cut -f1))"

# Without a pip of its own (whose bundled setuptools would shadow the installed one that
# torch requires): the installed pip installs into it, resolving every dependency offline.
python -m venv --system-site-packages --without-pip "$work/venv"
python -m pip --python "$work/venv/bin/python" install -q --no-index "$wheel[minari]"

mkdir "$work/run"
cd "$work/run"
HOME="$work/home" XDG_CACHE_HOME="$work/cache" OMP_NUM_THREADS=1 \
  "$work/venv/bin/python" "$repo/.ci/wheel_check.py" "$work/minari" "$repo"

# minari alone (the version environment.txt pins; its HDF5 storage also imports pillow),
# no d4morl-peda, no system packages.
python -m venv "$work/bare"
"$work/bare/bin/pip" install -q pillow "$(grep -E '^minari==' "$repo/environment.txt" \
  | sed 's/^minari==/minari[hdf5]==/')"
HOME="$work/home" MINARI_DATASETS_PATH="$work/minari" "$work/bare/bin/python" - <<'PY'
import importlib.util, json, os, pathlib, warnings

import minari

assert importlib.util.find_spec("peda") is None, "peda is importable in the bare venv"
root = pathlib.Path(os.environ["MINARI_DATASETS_PATH"])
(dataset_id,) = json.loads((root / "ids.json").read_text())
data = minari.load_dataset(dataset_id)
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    try:
        data.recover_environment()
    except ModuleNotFoundError as e:
        error = str(e)
    else:
        raise AssertionError("recover_environment worked without the package")
messages = [str(w.message) for w in caught]
assert any("Package d4morl-peda is not installed" in m and "pip install" in m
           for m in messages), messages
print(f"without the package: {messages[0]!r}, then {error!r}")
PY
echo "wheel check passed"
