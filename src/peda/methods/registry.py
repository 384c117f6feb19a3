"""Method names -> implementations, filled by auto-discovery.

Every module of the ``peda.methods`` package is imported once (``pkgutil``) and registers
its methods with :func:`register`, so a new method is one new module here plus its rule
file and config line (docs/methods.md, "Adding a method"); nothing else is edited. The
(P) and unconditioned twins are two registrations of one family differing only in
``fixed`` config values (docs/methods.md).
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass, field

#: name -> :class:`MethodSpec`; use :func:`get_method` (it discovers first).
METHODS: dict[str, "MethodSpec"] = {}
_discovered = False


@dataclass(eq=False)
class MethodSpec:
    """One row of the paper's tables: a path name, a display name and the family classes."""

    name: str
    display: str
    config_cls: type
    learner_cls: type
    policy_cls: type
    fixed: dict = field(default_factory=dict)
    description: str = ""
    module: str = ""

    def make_config(self, env_id: str, profile: str = "default", overrides=None):
        """The config for ``env_id`` under ``profile`` with the variant's fixed values and
        the user's ``overrides`` (``--set key=value``) applied, checked."""
        import dataclasses

        from peda.methods.base import apply_overrides

        cfg = self.config_cls.for_profile(profile, env_id)
        cfg = dataclasses.replace(cfg, **self.fixed)
        cfg = apply_overrides(cfg, overrides, self.name, self.fixed)
        cfg.check()
        return cfg


def register(name: str, display: str, config_cls: type, learner_cls: type, policy_cls: type,
             description: str = "", **fixed) -> MethodSpec:
    """Register a method; ``fixed`` are the config values that define this variant."""
    import sys

    module = sys._getframe(1).f_globals.get("__name__", "")
    old = METHODS.get(name)
    if old is not None and old.module != module:
        raise ValueError(f"method name {name!r} is registered twice ({old.module} and {module})")
    spec = MethodSpec(name, display, config_cls, learner_cls, policy_cls, dict(fixed),
                      description, module)
    METHODS[name] = spec
    return spec


def discover(refresh: bool = False) -> dict[str, MethodSpec]:
    """Import every module of the package (and of any directory added to its
    ``__path__``) so their :func:`register` calls run."""
    global _discovered
    if _discovered and not refresh:
        return METHODS
    import peda.methods as pkg

    for info in pkgutil.iter_modules(pkg.__path__):
        if not info.name.startswith("_"):
            importlib.import_module(f"{pkg.__name__}.{info.name}")
    _discovered = True
    return METHODS


def get_method(name: str) -> MethodSpec:
    discover()
    try:
        return METHODS[name]
    except KeyError:
        raise ValueError(f"unknown method {name!r}; known methods: "
                         f"{', '.join(sorted(METHODS))}") from None
