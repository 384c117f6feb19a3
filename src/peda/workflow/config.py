"""The workflow config: read, checked against the schema (defaults filled in), and every
method hyperparameter a run will use checked against the method's config class, so that a
misspelt key, a wrong type or an out-of-range value is one line naming it before any job
runs (``peda check-config``, and Snakemake's DAG build; docs/workflow.md).
"""

from __future__ import annotations

import copy
import math
from pathlib import Path

from peda.errors import ConfigKeyError

SCHEMA_PATH = "workflow/schemas/config.schema.yaml"
DEFAULT_CONFIG = "config/config.yaml"


class ConfigError(ValueError):
    """A config or schema problem, as one line naming the key or file."""


def repo_root(start: str | Path | None = None) -> Path:
    """The directory holding the workflow schema: ``start`` or a parent of it (default the
    working directory), else the checkout this package was installed from."""
    here = Path(start or Path.cwd()).resolve()
    for d in (here, *here.parents):
        if (d / SCHEMA_PATH).is_file():
            return d
    src_checkout = Path(__file__).resolve().parents[3]
    if (src_checkout / SCHEMA_PATH).is_file():
        return src_checkout
    raise ConfigError(f"cannot find {SCHEMA_PATH} above {here}; run from the repository root")


def resource_root() -> Path:
    """Where the schema, the default config and the shipped ensembles are read from: the
    checkout (:func:`repo_root`), else an installed wheel's copies of them
    (:data:`peda.resources.PACKAGE_DATA`)."""
    from peda.resources import PACKAGE_DATA

    try:
        return repo_root()
    except ConfigError:
        if (PACKAGE_DATA / SCHEMA_PATH).is_file():
            return PACKAGE_DATA
        raise


def load_schema(root: str | Path | None = None) -> dict:
    import yaml

    path = Path(root or resource_root()) / SCHEMA_PATH
    with open(path) as f:
        return yaml.safe_load(f)


def _key_path(path) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "(top level)"


def _error_line(err) -> str:
    """One line naming the offending key, for the most specific of the schema's errors."""
    where = _key_path(err.absolute_path)
    if err.validator == "additionalProperties" and isinstance(err.instance, dict):
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        keys = ", ".join(f"{where + '.' if err.absolute_path else ''}{k}" for k in extra)
        hint = f" (allowed here: {', '.join(allowed)})" if allowed else ""
        return f"unknown config key {keys}{hint}"
    if err.validator == "required":
        return f"config {where}: {err.message}"
    if err.validator == "propertyNames":
        return f"config {where}: key {err.instance!r} is not allowed here ({err.message})"
    return f"config key {where}: {err.message}"


def validate_config(cfg, schema: dict | None = None) -> dict:
    """``cfg`` checked against the schema with its defaults filled in (as
    ``snakemake.utils.validate`` does); raises :class:`ConfigError` naming the key."""
    import jsonschema
    from jsonschema import validators

    if not isinstance(cfg, dict):
        raise ConfigError(f"config must be a mapping, got {type(cfg).__name__}")
    schema = schema if schema is not None else load_schema()
    _check_finite(cfg, [])
    cfg = copy.deepcopy(cfg)
    base = validators.validator_for(schema, default=jsonschema.Draft202012Validator)

    def set_defaults(validator, properties, instance, sub):
        if isinstance(instance, dict):
            for prop, subschema in properties.items():
                if "default" in subschema:
                    instance.setdefault(prop, copy.deepcopy(subschema["default"]))
        yield from base.VALIDATORS["properties"](validator, properties, instance, sub)

    cls = validators.extend(base, {"properties": set_defaults})
    errors = list(cls(schema).iter_errors(cfg))
    if errors:
        # A misspelt key also makes its correct spelling "missing": name the misspelling.
        def rank(e):
            return (e.validator != "additionalProperties", e.validator == "required",
                    [str(p) for p in e.absolute_path], e.message)

        raise ConfigError(_error_line(min(errors, key=rank)))
    return cfg


def _check_finite(value, path: list) -> None:
    """Refuse a YAML ``.nan`` / ``.inf`` anywhere in the config, naming its key: a JSON
    schema's type ``number`` and its ranges accept NaN (every comparison with it is false),
    and no config value means anything as NaN or infinity."""
    if isinstance(value, dict):
        for k, v in value.items():
            _check_finite(v, [*path, k])
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _check_finite(v, [*path, i])
    elif isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(f"config key {_key_path(path)}: {value} is not a finite number")


def check_semantics(cfg: dict, methods: bool = True) -> None:
    """What the schema cannot say: methods are registered, every hyperparameter a training
    job will get is a field of its method's config with a value of the field's type that
    the method's ``check()`` accepts, and retraining does not overwrite the shipped data.

    ``methods=False`` skips the method checks, which import every method (and torch,
    ~1.4 s): the stages that train or evaluate no method (collect, fit-rtg, ...) run
    without them, since Snakemake and ``peda dvc-yaml`` check the whole config up front
    and ``peda train`` / ``peda evaluate`` check it again (docs/workflow.md)."""
    _check_envs(cfg)
    _check_behavior(cfg)
    if methods:
        _check_methods(cfg)


def _check_methods(cfg: dict) -> None:
    from peda.methods import METHODS, get_method

    known = ", ".join(sorted(METHODS))
    for i, m in enumerate(cfg["methods"]):
        if m not in METHODS:
            raise ConfigError(f"config key methods[{i}]: {m!r} is not a registered method "
                              f"(known: {known}; a method is a module in src/peda/methods)")
    for name, ablation in cfg.get("ablations", {}).items():
        for i, m in enumerate(ablation["methods"]):
            if m not in METHODS:
                raise ConfigError(f"config key ablations.{name}.methods[{i}]: {m!r} is not a "
                                  f"registered method (known: {known})")
    for i, m in enumerate((cfg.get("ood") or {}).get("methods", [])):
        if m not in METHODS:
            raise ConfigError(f"config key ood.methods[{i}]: {m!r} is not a registered method "
                              f"(known: {known})")
    for key in HYPERPARAMETER_KEYS:
        for m in cfg.get(key, {}):
            if m not in METHODS:
                raise ConfigError(f"config key {key}.{m}: no such method (known: {known})")
            base = vector_rtg_base(m)
            if base:
                raise ConfigError(f"config key {key}.{m}: a 1-dim RTG twin trains with its "
                                  f"vector-RTG method's values; set them in {key}.{base}")
    # Every (method, env, quality) a training job may get: the main grid, the methods a key
    # names on the main grid, and each ablation's methods (with their vector-RTG twins) on
    # its envs and qualities.
    grid_of: dict[str, dict] = {}     # method -> {(env, quality)}, in config order
    main = [(env, q) for env in cfg["envs"] for q in cfg["datasets"]["qualities"]]
    for m in set(cfg["methods"]) | {m for key in HYPERPARAMETER_KEYS for m in cfg.get(key, {})}:
        grid_of.setdefault(m, {}).update(dict.fromkeys(main))
    for ablation in cfg.get("ablations", {}).values():
        for m in ablation["methods"]:
            for name in filter(None, (m, vector_rtg_base(m))):
                grid_of.setdefault(name, {}).update(dict.fromkeys(
                    (env, q) for env in ablation["envs"] for q in ablation["qualities"]))
    ood = cfg.get("ood") or {}
    for m in ood.get("methods", []):
        grid_of.setdefault(m, {}).update(dict.fromkeys(
            (env, q) for env in ood["envs"] for q in ood["qualities"]))
    for m in sorted(grid_of):
        spec = get_method(m)
        for env, quality in grid_of[m]:
            layers = hyperparameter_layers(cfg, m, env, quality)
            try:
                spec.make_config(resolve_layers(layers))
            except ValueError as e:
                key = e.key if isinstance(e, ConfigKeyError) else None
                where = _culprit(layers, key) or layers[0][0]
                by_quality = len(layers) == 3 and where.startswith(f"{layers[2][0]}.")
                on = f"{m} on {env}" + (f", {quality} data" if by_quality else "")
                raise ConfigError(f"config key {where} ({on}): {e}") from None


def _check_envs(cfg: dict) -> None:
    """Every environment the config names is registered (:mod:`peda.envs.registry`): the
    schema cannot list them, since a module of one's own adds one."""
    from peda.envs.registry import env_ids

    known = env_ids()

    def check(key: str, env) -> None:
        if env not in known:
            raise ConfigError(f"config key {key}: {env!r} is not a registered environment "
                              f"(known: {', '.join(known)}; an environment is a module, "
                              f"docs/tutorials/add-environment.md)")

    for i, env in enumerate(cfg["envs"]):
        check(f"envs[{i}]", env)
    for name, ablation in cfg.get("ablations", {}).items():
        for i, env in enumerate(ablation["envs"]):
            check(f"ablations.{name}.envs[{i}]", env)
    for i, env in enumerate((cfg.get("ood") or {}).get("envs", [])):
        check(f"ood.envs[{i}]", env)
    for m, by_env in cfg.get("method_env_params", {}).items():
        for env in by_env:
            check(f"method_env_params.{m}.{env}", env)
    for env in cfg["eval"].get("divisions_by_env", {}):
        check(f"eval.divisions_by_env.{env}", env)


def _check_behavior(cfg: dict) -> None:
    beh = cfg["behavior"]
    retrain_out = beh.get("retrain", {}).get("out", "data/behavior_retrained")
    if Path(retrain_out) == Path(beh["dir"]):
        # The shipped ensembles are source files: a rule that writes them would make
        # every code edit under src/peda/behavior look like a reason to retrain.
        raise ConfigError("config key behavior.retrain.out must differ from behavior.dir "
                          "(retrained ensembles are used by pointing behavior.dir at them)")


def vector_rtg_base(method: str) -> str | None:
    """The vector-RTG method of a 1-dim RTG twin (``modt_1d`` -> ``modt``), else None
    (:func:`peda.methods.vector_rtg_method`: the pairing comes from the registry)."""
    from peda.methods import vector_rtg_method

    return vector_rtg_method(method)


#: The config keys of a method's hyperparameters, weakest first (over its dataclass).
HYPERPARAMETER_KEYS = ("method_params", "method_env_params")
#: The layer a hyperparameter comes from when no config entry sets it: the method's config
#: dataclass default (the paper's value).
DATACLASS_LAYER = "dataclass"


def hyperparameter_layers(cfg: dict, method: str, env: str,
                          quality: str | None = None) -> list[tuple[str, dict]]:
    """The config entries a training job's hyperparameters come from, weakest first, each
    winning over the method's config dataclass defaults: ``method_params.M``, then
    ``method_env_params.M.ENV``, whose ``expert:`` / ``amateur:`` entry (listed after the
    rest of it, a part of the same layer) wins for a dataset of that quality (none when
    ``quality`` is None). ``M`` is the method, or for a 1-dim RTG twin its vector-RTG
    method, so the ablation compares the two at the same budget."""
    m = vector_rtg_base(method) or method
    entry = cfg.get("method_env_params", {}).get(m, {}).get(env, {})
    env_values, quality_values = split_env_entry(entry, quality)
    layers = [(f"method_params.{m}", cfg.get("method_params", {}).get(m, {})),
              (f"method_env_params.{m}.{env}", env_values)]
    if quality is not None:
        layers.append((f"method_env_params.{m}.{env}.{quality}", quality_values))
    return layers


def split_env_entry(entry: dict, quality: str | None) -> tuple[dict, dict]:
    """An environment's entry of hyperparameters as its two parts: the values for every
    quality, and its ``expert:`` / ``amateur:`` entry for ``quality`` (empty for None),
    which wins over them on that quality's data."""
    from peda.vocab import QUALITIES

    return ({k: v for k, v in entry.items() if k not in QUALITIES},
            entry.get(quality, {}) if quality is not None else {})


def job_hyperparameters(cfg: dict, method: str, env: str, quality: str | None = None):
    """What one training job trains with: ``(config, layer)``, the method's checked config
    dataclass (:meth:`peda.methods.MethodSpec.make_config` of the resolved layers, as
    ``peda train`` builds it) and, for each field not fixed by the method's registration,
    the layer its value comes from (:data:`DATACLASS_LAYER` or a config entry of
    :func:`hyperparameter_layers`); what ``peda check-config --show`` prints."""
    from dataclasses import fields

    from peda.methods import get_method

    spec = get_method(method)
    layers = hyperparameter_layers(cfg, method, env, quality)
    conf = spec.make_config(resolve_layers(layers))
    layer = {f.name: DATACLASS_LAYER for f in fields(conf) if f.name not in spec.fixed}
    for where, entry in layers:
        layer.update({k: where for k in entry if k in layer})
    return conf, layer


def resolve_layers(layers) -> dict:
    out: dict = {}
    for _, layer in layers:
        out.update(layer)
    return dict(sorted(out.items()))


def _culprit(layers, key: str | None) -> str | None:
    """The strongest config entry that sets ``key`` (the key a
    :class:`peda.errors.ConfigKeyError` carries)."""
    if key is None:
        return None
    for where, layer in reversed(layers):
        if key in layer:
            return f"{where}.{key}"
    return None


#: The top-level key of a config that starts from another one (:func:`read_config_file`).
EXTENDS = "extends"


def merge_configs(base: dict, over: dict) -> dict:
    """``over`` on top of ``base``: a mapping merges key by key (so an overlay's
    ``method_params: {mine: {...}}`` adds to the base's), any other value (a list such as
    ``methods``, a number, ``null``) replaces the base's."""
    out = copy.deepcopy(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge_configs(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def resolve_extends(cfg: dict, path: str | Path, _chain: tuple = ()) -> dict:
    """``cfg`` (read from ``path``) with its ``extends: BASE`` resolved: BASE (a path
    relative to ``path``'s folder, itself possibly extending another) merged under the
    rest of ``cfg`` by :func:`merge_configs`. A config without the key is returned as is."""
    if not isinstance(cfg, dict) or EXTENDS not in cfg:
        return cfg
    ref = cfg[EXTENDS]
    if not isinstance(ref, str) or not ref.strip():
        raise ConfigError(f"{path}: config key extends must be a config file's path, "
                          f"got {ref!r}")
    base_path = Path(path).parent / ref
    chain = _chain or (Path(path).resolve(),)
    if base_path.resolve() in chain:
        loop = " -> ".join(str(p) for p in (*chain, base_path.resolve()))
        raise ConfigError(f"{path}: config extends itself ({loop})")
    if not base_path.is_file():
        raise ConfigError(f"{path}: config key extends names {ref!r}, but {base_path} "
                          f"is not a file")
    base = read_config_file(base_path, (*chain, base_path.resolve()))
    return merge_configs(base, {k: v for k, v in cfg.items() if k != EXTENDS})


def read_config_file(path: str | Path, _chain: tuple = ()) -> dict:
    """The mapping a config file means, before the schema: its YAML, with ``extends:``
    resolved (:func:`resolve_extends`), so that an overlay such as ``config/prmorl.yaml``
    says only what it changes (docs/workflow.md "Configs")."""
    import yaml

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"config file not found: {path}")
    try:
        with open(path) as f:
            cfg = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise ConfigError(f"{path}: not valid YAML: {str(e).splitlines()[0]}") from None
    if cfg is None:
        return {}
    if not isinstance(cfg, dict):
        raise ConfigError(f"{path}: config must be a mapping, got {type(cfg).__name__}")
    return resolve_extends(cfg, path, _chain)


def load_config(path: str | Path, root: str | Path | None = None) -> dict:
    """The config at ``path`` (``extends:`` resolved, :func:`read_config_file`), checked
    against the schema with its defaults filled in (:class:`peda.workflow.plan.Plan` adds
    :func:`check_semantics`)."""
    cfg = read_config_file(path)
    try:
        return validate_config(cfg, load_schema(root))
    except ConfigError as e:
        raise ConfigError(f"{path}: {e}") from None
