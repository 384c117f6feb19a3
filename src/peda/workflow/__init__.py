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
