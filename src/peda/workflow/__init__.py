"""The workflow's single source of truth, along the stage contracts (docs/workflow.md):

* :mod:`peda.workflow.config`: the config file, schema and hyperparameter validation;
* :mod:`peda.workflow.layout`: artifact paths and dataset names;
* :mod:`peda.workflow.stages`: one record per stage (selection, resolver, sources, the
  config keys it reads, outputs), from which the rules' paths, the short form, the code
  dependencies and the DVC params derive, and ``flags``, which writes a job's typed
  arguments as its full flags;
* :mod:`peda.workflow.plan`: every job's inputs, outputs, resources and typed arguments;
* :mod:`peda.workflow.commands`: the short ``peda STAGE --config C ...`` form the jobs run,
  which calls the stage with those typed arguments;
* :mod:`peda.workflow.dvc`: ``dvc.yaml``, ``ablations/dvc.yaml`` and ``ood/dvc.yaml``;
* :mod:`peda.workflow.cli`: ``peda dvc-yaml``, ``peda check-config`` (imported only by
  :mod:`peda.cli`, by name);
* :mod:`peda.workflow.scheduler`: a workaround for Snakemake's rate-limiter timers,
  installed when the config asks for it (the workflow profile does).
"""

from peda.workflow.config import (DEFAULT_CONFIG, SCHEMA_PATH, ConfigError, load_config,
                                  load_schema, read_config_file, repo_root, resolve_extends,
                                  validate_config)
from peda.workflow.dvc import (ABLATIONS_DVC, OOD_DVC, dvc_ablation_stages,
                               dvc_ablations_yaml, dvc_ood_stages, dvc_ood_yaml, dvc_stages,
                               dvc_yaml)
from peda.workflow.layout import (BENCHMARKS, CURVES, DATASET_STATS, LOGS, MINARI_ROOT, MODEL_DIR,
                                  MODEL_FILES, OOD, PLOTS, TABLES, DatasetId)
from peda.workflow.plan import METHOD_STAGES, STAGE_SOURCES, Plan
from peda.workflow.stages import flags

__all__ = ["ABLATIONS_DVC", "BENCHMARKS", "CURVES", "DATASET_STATS", "DEFAULT_CONFIG", "LOGS",
           "METHOD_STAGES", "MINARI_ROOT", "MODEL_DIR", "MODEL_FILES", "OOD", "OOD_DVC", "PLOTS", "SCHEMA_PATH",
           "STAGE_SOURCES", "TABLES", "ConfigError", "DatasetId", "Plan",
           "dvc_ablation_stages", "dvc_ablations_yaml", "dvc_ood_stages", "dvc_ood_yaml", "dvc_stages", "dvc_yaml",
           "flags", "load_config", "read_config_file", "resolve_extends",
           "load_schema", "repo_root", "validate_config"]
