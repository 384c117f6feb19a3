"""The package version, in a module of its own so that the modules recording it
(provenance, the Minari export, ``peda --version``) need not import the ``peda`` package,
whose ``load_d4morl`` sits above the workflow layer (docs/architecture.md, "Layers")."""

__version__ = "0.1.0"

#: The distribution name on the package index (``pip install d4morl-peda``; pyproject.toml
#: ``[project] name``): the import name ``peda`` is an unrelated project there.
DISTRIBUTION = "d4morl-peda"
