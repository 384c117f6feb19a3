"""The repository files an installed wheel carries: the workflow schema, the configs and the
shipped behaviour ensembles, under ``peda/_data/`` at their repository paths (pyproject.toml
``[tool.d4morl-peda] package-files``; setup.py copies them at build time). A checkout reads
its own files instead (:func:`peda.workflow.config.resource_root`)."""

from __future__ import annotations

from pathlib import Path

#: The root of the packaged copies: ``PACKAGE_DATA / "config/config.yaml"`` and so on.
PACKAGE_DATA = Path(__file__).resolve().parent / "_data"
