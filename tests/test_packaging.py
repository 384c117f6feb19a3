"""The distribution (pyproject.toml, setup.py, src/peda/resources.py): its name, the
package data the wheel carries, and where the package reads and writes outside a checkout.
.ci/wheel_check.sh installs the wheel in a fresh venv and uses it there."""

from __future__ import annotations

import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text())


def test_the_distribution_name_is_declared_once_and_used_in_messages():
    from peda import minari_export
    from peda.version import DISTRIBUTION, __version__

    project = PYPROJECT["project"]
    assert project["name"] == DISTRIBUTION == "d4morl-peda"
    assert project["version"] == __version__
    # numpy and pandas as pinned have no wheels for older Pythons
    assert project["requires-python"] == ">=3.11"
    assert "package-data" not in PYPROJECT["tool"].get("setuptools", {})   # no py.typed claim
    assert minari_export.NAMESPACE == DISTRIBUTION
    with pytest.MonkeyPatch.context() as m:
        m.setitem(sys.modules, "minari", None)
        with pytest.raises(ImportError, match=r"pip install 'd4morl-peda\[minari\]'"):
            minari_export._require_minari()


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """The wheel built from a copy of the checkout's files (as .ci/wheel_check.sh builds it:
    an in-place build would leave build/ and an egg-info in the checkout)."""
    import shutil

    tmp = tmp_path_factory.mktemp("wheel")
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others",
                             "--exclude-standard"], cwd=REPO, check=True, capture_output=True,
                            text=True).stdout.split("\0")
    for rel in filter(None, listed):
        if (REPO / rel).is_file():
            (tmp / "src" / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(REPO / rel, tmp / "src" / rel)
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps",
                    "--no-build-isolation", str(tmp / "src"), "-w", str(tmp / "dist")],
                   check=True, capture_output=True, timeout=300)
    (path,) = (tmp / "dist").glob("*.whl")
    return path


def test_the_wheel_carries_the_checkouts_files_byte_for_byte(wheel):
    sys.path.insert(0, str(REPO))
    try:
        from setup import package_files
    finally:
        sys.path.remove(str(REPO))
    files = package_files()
    assert {"workflow/schemas/config.schema.yaml", "config/config.yaml",
            "data/behavior/MO-Hopper-v2/policies.npz"} <= set(files)
    from peda.vocab import ENV_IDS

    assert {f"data/behavior/{e}/ensemble.json" for e in ENV_IDS} <= set(files)
    assert wheel.name.startswith("d4morl_peda-")
    with zipfile.ZipFile(wheel) as z:
        data = {n.removeprefix("peda/_data/"): n for n in z.namelist()
                if n.startswith("peda/_data/")}
        assert sorted(data) == files
        for rel in files:
            assert z.read(data[rel]) == (REPO / rel).read_bytes(), rel
        assert not [n for n in z.namelist() if n.endswith("py.typed")]


def test_outside_a_checkout_the_schema_comes_from_the_package_data(tmp_path, monkeypatch):
    import shutil

    from peda import resources
    from peda.workflow import config

    fake = tmp_path / "site" / "_data"
    shutil.copytree(REPO / "workflow/schemas", fake / "workflow/schemas")
    monkeypatch.setattr(resources, "PACKAGE_DATA", fake)
    monkeypatch.setattr(config, "__file__", str(tmp_path / "site/peda/workflow/config.py"))
    monkeypatch.chdir(tmp_path)
    with pytest.raises(config.ConfigError, match="cannot find workflow/schemas"):
        config.repo_root()
    assert config.resource_root() == fake
    assert config.load_schema() == config.load_schema(REPO)
    monkeypatch.chdir(REPO)
    assert config.resource_root() == REPO      # a checkout reads its own files


def test_load_d4morl_writes_to_peda_data_else_the_checkout_else_the_cache(tmp_path, monkeypatch):
    from peda import loader
    from peda.workflow import config

    monkeypatch.setenv("PEDA_DATA", str(tmp_path / "mine"))
    assert loader._workflow_dir() == tmp_path / "mine"
    monkeypatch.delenv("PEDA_DATA")
    monkeypatch.chdir(REPO)
    assert loader._workflow_dir() == REPO
    monkeypatch.setattr(config, "__file__", str(tmp_path / "site/peda/workflow/config.py"))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    assert loader._workflow_dir() == tmp_path / "cache" / "d4morl-peda"
