"""The reference pages docs/reference/config.md and docs/reference/cli.md, generated from
the config schema and the ``peda`` parsers (``peda docs-reference``, :mod:`peda.reference.cli`)."""
