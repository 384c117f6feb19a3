"""The wheel's package data: the repository files listed in pyproject.toml
``[tool.d4morl-peda] package-files``, copied at build time to ``peda/_data/`` at the same
relative paths (``peda.resources``), so that the checkout holds the only copy and the
workflow reads them where Snakemake's conventions put them. An editable install reads the
checkout itself and copies nothing."""

import shutil
import tomllib
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.command.sdist import sdist

ROOT = Path(__file__).resolve().parent
DATA_DIR = ("peda", "_data")


def package_files() -> list[str]:
    """The repository paths (relative, sorted) that ``package-files`` matches."""
    with open(ROOT / "pyproject.toml", "rb") as f:
        patterns = tomllib.load(f)["tool"]["d4morl-peda"]["package-files"]
    files = set()
    for pattern in patterns:
        matched = [p for p in ROOT.glob(pattern) if p.is_file()]
        if not matched:
            raise SystemExit(f"pyproject.toml package-files: {pattern!r} matches no file")
        files.update(p.relative_to(ROOT).as_posix() for p in matched)
    return sorted(files)


def copy_files(dest: Path) -> None:
    for rel in package_files():
        target = dest / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(ROOT / rel, target)


class BuildPyWithData(build_py):
    def run(self):
        super().run()
        if not getattr(self, "editable_mode", False):
            copy_files(Path(self.build_lib).joinpath(*DATA_DIR))


class SdistWithData(sdist):
    """The sdist keeps the files at their repository paths, for a wheel built from it."""

    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, files)
        copy_files(Path(base_dir))


if __name__ == "__main__":      # as setuptools runs it; tests import package_files
    setup(cmdclass={"build_py": BuildPyWithData, "sdist": SdistWithData})
