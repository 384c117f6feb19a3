"""Method names -> implementations, filled by auto-discovery: the only declaration of a method.

Every module of the ``peda.methods`` package is imported once (``pkgutil``) and registers
its methods with :func:`register`, so a new method is one new module here plus its config
line (docs/methods.md, "Adding a method"); nothing else is edited. What the workflow needs
to know about a method comes from its registration: its display name (the tables), its
config class, whether it wants a GPU, and its source files (the module and
the ``peda.methods`` modules it imports, :meth:`MethodSpec.source_modules`), whose edits
rerun its jobs. The (P) and unconditioned twins are two registrations of one family
differing only in ``fixed`` config values (docs/methods.md).
"""

from __future__ import annotations

import ast
import dataclasses
import importlib
import importlib.util
import pkgutil
from dataclasses import dataclass, field
from pathlib import Path

#: name -> :class:`MethodSpec`; use :func:`get_method` (it discovers first).
METHODS: dict[str, "MethodSpec"] = {}
#: Modules of the package that failed to import: module name -> one-line reason naming the
#: file. Their methods are missing; every other method still works (docs/faults.md).
BROKEN: dict[str, str] = {}
_discovered = False


@dataclass(eq=False)
class MethodSpec:
    """One row of the paper's tables: a path name, a display name and the family classes.

    ``gpu``: the method asks for a GPU when the workflow config's ``train.gpu`` is on.
    ``bf16_inference``: its policy acts under bf16 autocast when the workflow config's
    ``eval.bf16_inference`` is on (``peda evaluate --precision bf16``; docs/evaluation.md
    "Precision").
    """

    name: str
    display: str
    config_cls: type
    learner_cls: type
    policy_cls: type
    fixed: dict = field(default_factory=dict)
    description: str = ""
    module: str = ""
    gpu: bool = False
    bf16_inference: bool = False

    def make_config(self, overrides=None):
        """The config a job trains with: the config class's defaults (the paper's values)
        with the variant's fixed values, then ``overrides`` (a workflow config's layers,
        :func:`peda.workflow.config.hyperparameter_layers`, or ``--set key=value``),
        checked."""
        import dataclasses

        from peda.methods.base import apply_overrides

        cfg = dataclasses.replace(self.config_cls(), **self.fixed)
        cfg = apply_overrides(cfg, overrides, self.name, self.fixed)
        cfg.check()
        return cfg

    def source_modules(self) -> list[str]:
        """The ``peda.methods`` modules this method's code is made of: its own module and,
        transitively, every module of the package it imports (at any depth of the file,
        so imports inside functions count). Edits to these rerun its jobs; another
        family's module is not among them."""
        package = __name__.rsplit(".", 1)[0]
        seen: list[str] = []
        todo = [self.module]
        while todo:
            mod = todo.pop()
            if mod in seen or not mod.startswith(package + "."):
                continue
            seen.append(mod)
            todo += _package_imports(mod, package)
        return sorted(seen)


def _package_imports(module: str, package: str) -> list[str]:
    """Modules of ``package`` that ``module``'s source imports (read, not executed)."""
    spec = importlib.util.find_spec(module)
    if spec is None or not spec.origin or not spec.origin.endswith(".py"):
        return []
    tree = ast.parse(Path(spec.origin).read_text(), filename=spec.origin)
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.append(node.module)
            out += [f"{node.module}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            out += [a.name for a in node.names]
    here = Path(spec.origin).parent
    return [m for m in out if m.startswith(package + ".")
            and (here / f"{m[len(package) + 1:]}.py").is_file()]


def register(name: str, display: str, config_cls: type, learner_cls: type, policy_cls: type,
             description: str = "", *, gpu: bool = False, bf16_inference: bool = False,
             **fixed) -> MethodSpec:
    """Register a method; ``fixed`` are the config values that define this variant.

    The policy class loads its artifact's config with ``config_cls``: it is set here
    when the policy class leaves it out, so the two cannot disagree (a policy built on
    the base config would silently drop the method's own fields)."""
    import sys

    from peda.methods.base import BaseConfig

    module = sys._getframe(1).f_globals.get("__name__", "")
    old = METHODS.get(name)
    if old is not None and old.module != module:
        raise ValueError(f"method name {name!r} is registered twice ({old.module} and {module})")
    if not (isinstance(config_cls, type) and issubclass(config_cls, BaseConfig)):
        raise TypeError(f"method {name!r}: config_cls must be a dataclass derived from "
                        f"peda.methods.base.BaseConfig")
    own = policy_cls.__dict__.get("config_cls")
    if own is None:
        policy_cls.config_cls = config_cls
    elif own is not config_cls:
        raise TypeError(f"method {name!r}: {policy_cls.__name__}.config_cls is "
                        f"{own.__name__}, but the method is registered with {config_cls.__name__}")
    unknown = set(fixed) - {f.name for f in dataclasses.fields(config_cls)}
    if unknown:
        raise TypeError(f"method {name!r}: fixed values {sorted(unknown)} are not fields of "
                        f"{config_cls.__name__}")
    spec = MethodSpec(name, display, config_cls, learner_cls, policy_cls, dict(fixed),
                      description, module, bool(gpu), bool(bf16_inference))
    METHODS[name] = spec
    return spec


def discover(refresh: bool = False) -> dict[str, MethodSpec]:
    """Import every module of the package (and of any directory added to its
    ``__path__``) so their :func:`register` calls run.

    A module that fails to import (a syntax error, a missing dependency, an exception at
    import time) is skipped with one warning line on stderr naming its file, and recorded
    in :data:`BROKEN`; the other modules' methods stay usable.
    """
    global _discovered
    if _discovered and not refresh:
        return METHODS
    import sys

    from peda.errors import import_failure

    # The package this module belongs to, imported before any of its modules can be.
    pkg = sys.modules[__name__.rpartition(".")[0]]

    BROKEN.clear()
    warned = set()  # one line per fault, also when several modules share it
    for info in pkgutil.iter_modules(pkg.__path__):
        if info.name.startswith("_"):
            continue
        module = f"{pkg.__name__}.{info.name}"
        try:
            importlib.import_module(module)
        except Exception as e:  # noqa: BLE001 - any import failure is reported, not raised
            origin = getattr(info.module_finder, "path", "")
            reason = import_failure(e, f"{origin}/{info.name}.py" if origin else module)
            if reason not in warned:
                print(f"peda: warning: method module skipped: {reason}", file=sys.stderr)
                warned.add(reason)
            BROKEN[module] = reason
    _discovered = True
    return METHODS


def vector_rtg_method(name: str) -> str | None:
    """The vector-RTG method whose 1-dim RTG twin ``name`` is (``morvs_p_1d`` ->
    ``morvs_p``), else None: the registration with the same classes and the same fixed
    values less ``scalar_rtg`` (docs/methods.md), so the pairing comes from the
    registrations, not from the names."""
    discover()
    spec = METHODS.get(name)
    if spec is None or spec.fixed.get("scalar_rtg") is not True:
        return None
    fixed = {k: v for k, v in spec.fixed.items() if k != "scalar_rtg"}
    classes = (spec.config_cls, spec.learner_cls, spec.policy_cls)
    for other, b in METHODS.items():
        if b.fixed == fixed and (b.config_cls, b.learner_cls, b.policy_cls) == classes:
            return other
    return None


def get_method(name: str) -> MethodSpec:
    discover()
    try:
        return METHODS[name]
    except KeyError:
        broken = "".join(f"; not importable: {r}" for r in dict.fromkeys(BROKEN.values()))
        raise ValueError(f"unknown method {name!r}; known methods: "
                         f"{', '.join(sorted(METHODS))}{broken}") from None
