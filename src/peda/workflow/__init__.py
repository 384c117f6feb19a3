"""The workflow's single source of truth, along the stage contracts (docs/workflow.md):

* :mod:`peda.workflow.config`: the config file, schema and hyperparameter validation;
* :mod:`peda.workflow.layout`: artifact paths and dataset names;
* :mod:`peda.workflow.stages`: one record per stage (selection, resolver, sources, the
  config keys it reads, outputs) beside its resolver (a job's typed arguments), from
  which the rules' paths, the short form, the code dependencies and the DVC params
  derive, and ``flags``, which writes a job's typed arguments as its full flags;
* :mod:`peda.workflow.plan`: the config's datasets and jobs, their paths, code
  dependencies and resources;
* :mod:`peda.workflow.commands`: the short ``peda STAGE --config C ...`` form the jobs run,
  which calls the stage with those typed arguments;
* :mod:`peda.workflow.dvc`: ``dvc.yaml``, ``ablations/dvc.yaml`` and ``ood/dvc.yaml``;
* :mod:`peda.workflow.cli`: ``peda dvc-yaml``, ``peda check-config`` (imported only by
  :mod:`peda.cli`, by name);
* :mod:`peda.workflow.scheduler`: a workaround for Snakemake's rate-limiter timers,
  installed when the config asks for it (the workflow profile does).

Each name is imported from its module (``from peda.workflow.plan import Plan``): the
package re-exports nothing, so no module of it imports itself through the package.
"""
