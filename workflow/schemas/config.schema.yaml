$schema: "https://json-schema.org/draft/2020-12/schema"
title: peda workflow configuration
description: >-
  One file drives the whole DAG (config/config.yaml, config/smoke.yaml, config/paper.yaml).
  Snakemake validates it with snakemake.utils.validate; `peda check-config` and
  `peda dvc-yaml` validate it with the same schema (src/peda/workflow/config.py). Every object is
  closed: a misspelt key is an error naming it.
type: object
additionalProperties: false
required: [envs, behavior, datasets, rtg, methods, seeds, train, eval]

$defs:
  count:
    type: integer
    minimum: 1
  optional_count:
    type: [integer, "null"]
    minimum: 1
  env_id:
    description: >-
      a registered environment id (the six D4MORL ones, or one added as a module:
      docs/tutorials/add-environment.md); peda.workflow.config checks it against the registry
    type: string
    minLength: 1
  envs:
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/env_id"}
  qualities:
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [expert, amateur]}
  dists:
    description: uniform = High-H, wide = Med-H, narrow = Low-H
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [uniform, wide, narrow]}
  variant:
    description: shattered = MODULI's Shattered, trimmed = MODULI's Narrow (15 % cut at each end)
    enum: [shattered, trimmed]
  methods:
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/method_name"}
  method_name:
    type: string
    pattern: "^[a-z][a-z0-9_]*$"
    not: {const: behavior}
  set_value:
    description: one `--set key=value` for `peda train`
    type: [string, number, boolean, "null"]
  set_map:
    type: object
    propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/set_value"}
  env_set_map:
    description: "a set_map whose `expert:` / `amateur:` set_map wins for that quality"
    type: object
    propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*$"}
    properties:
      expert: {$ref: "#/$defs/set_map"}
      amateur: {$ref: "#/$defs/set_map"}
    additionalProperties: {$ref: "#/$defs/set_value"}
  stage_resources:
    type: object
    additionalProperties: false
    properties:
      mem_mb: {$ref: "#/$defs/count"}
      runtime: {description: minutes, $ref: "#/$defs/count"}

properties:
  envs:
    description: registered environment ids (the six D4MORL ones by default)
    $ref: "#/$defs/envs"

  behavior:
    type: object
    additionalProperties: false
    required: [dir]
    properties:
      dir:
        description: >-
          where the behaviour ensembles are read from ({dir}/{env}/ensemble.json +
          policies.npz); data/behavior is shipped in git
        type: string
        minLength: 1
      retrain:
        description: the explicit `snakemake train_behavior` target (never part of `all`)
        type: object
        additionalProperties: false
        default: {}
        properties:
          out: {type: string, minLength: 1, default: data/behavior_retrained}
          work_dir: {type: string, minLength: 1, default: data/behavior_train}
          steps_per_weight: {$ref: "#/$defs/optional_count", default: null}
          round_steps: {$ref: "#/$defs/optional_count", default: null}
          snapshot_every: {$ref: "#/$defs/optional_count", default: null}
          seed: {type: [integer, "null"], minimum: 0, default: null}

  datasets:
    type: object
    additionalProperties: false
    required: [n_traj, qualities, dists, seed]
    properties:
      n_traj: {description: trajectories per dataset (paper 50000), $ref: "#/$defs/count"}
      qualities: {$ref: "#/$defs/qualities"}
      dists: {$ref: "#/$defs/dists"}
      variants:
        description: MODULI variants made from every dataset (data + statistics only)
        type: array
        uniqueItems: true
        items: {$ref: "#/$defs/variant"}
        default: []
      seed: {type: integer, minimum: 0}
      batch_size: {description: environments stepped in lockstep, $ref: "#/$defs/count", default: 64}

  rtg:
    type: object
    additionalProperties: false
    properties:
      fit_on:
        description: >-
          expert = the paper (every quality's regressor is fitted on the expert dataset of the
          same env and dist); same = each dataset's own trajectories
        enum: [expert, same]
        default: expert
      best_fraction:
        description: fit only on this fraction of the best trajectories per preference region
        type: [number, "null"]
        exclusiveMinimum: 0
        maximum: 1
        default: null

  methods:
    description: >-
      the methods to train and report, by path name: each is registered by a module in
      src/peda/methods (peda.methods.register)
    $ref: "#/$defs/methods"

  ablations:
    description: >-
      the paper's ablation tables, {name: selection}: the explicit target `snakemake
      ablations` trains and evaluates what the main grid lacks and writes
      results/ablations/{name}/ (docs/workflow.md "Ablations"); never part of `all`. The
      tables also read High-H next to Med-H / Low-H and a 1-dim RTG twin's vector-RTG method.
    type: object
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [envs, qualities, dists, methods]
      properties:
        envs: {$ref: "#/$defs/envs"}
        qualities: {$ref: "#/$defs/qualities"}
        dists: {$ref: "#/$defs/dists"}
        methods: {$ref: "#/$defs/methods"}
    default: {}

  ood:
    description: >-
      out-of-distribution preferences: the explicit target `snakemake ood` trains the methods
      on the complete (High-H) datasets of these envs and qualities and on their Shattered /
      Narrow variants, evaluates all on the target's own lattice (`eval` below) and writes
      results/ood/ (docs/workflow.md "OOD"); never part of `all`. Models the main grid has
      are reused.
    type: object
    additionalProperties: false
    required: [envs, qualities, methods]
    properties:
      envs: {$ref: "#/$defs/envs"}
      qualities: {$ref: "#/$defs/qualities"}
      methods: {$ref: "#/$defs/methods"}
      variants:
        description: the variants trained on (default both)
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/variant"}
      front:
        description: >-
          the front approximator RD compares with (`peda fit-front`, one per complete
          dataset, docs/evaluation.md); an absent key takes MODULI's value
        type: object
        additionalProperties: false
        properties:
          steps: {description: optimiser steps (MODULI 100000), $ref: "#/$defs/count"}
      eval:
        description: >-
          the ood target's own evaluation protocol (`peda evaluate` and `peda
          evaluate-behavior` into results/ood_eval/, every run of the target, the complete
          datasets' included): the lattice and episodes given here, the rest of `eval`
          (aggregate, seed, bf16_inference) as the main grid's. Finer than the main grid's
          so that MODULI's OOD rule finds lattice points inside the removed intervals
          (docs/evaluation.md "Out-of-distribution preferences")
        type: object
        additionalProperties: false
        default: {}
        properties:
          divisions_2obj: {description: "lattice step 1/N, N+1 points (MODULI 500)", $ref: "#/$defs/count", default: 200}
          divisions_3obj: {description: "lattice step 1/N, (N+1)(N+2)/2 points (MODULI 24: 325)", $ref: "#/$defs/count", default: 24}
          divisions_by_env:
            description: per-environment lattice step 1/N, winning over divisions_2obj / divisions_3obj
            type: object
            propertyNames: {$ref: "#/$defs/env_id"}
            additionalProperties: {$ref: "#/$defs/count"}
            default: {}
          episodes: {description: "episodes per preference (MODULI 3); absent: eval.episodes", $ref: "#/$defs/count"}

  method_params:
    description: >-
      the second of a training job's three hyperparameter layers: per method, {method:
      {key: value}} (keys: its config dataclass's fields), winning over the dataclass
      defaults (the paper's values); a 1-dim RTG twin trains with its vector-RTG method's
      values (`peda check-config --show` prints every job's values and their layers)
    type: object
    propertyNames: {$ref: "#/$defs/method_name"}
    additionalProperties: {$ref: "#/$defs/set_map"}
    default: {}

  method_env_params:
    description: >-
      the third layer: per method and environment, {method: {env: {key: value}}}, winning
      over method_params; an `expert:` / `amateur:` map in an env's entry wins for the
      datasets of that quality
    type: object
    propertyNames: {$ref: "#/$defs/method_name"}
    additionalProperties:
      type: object
      propertyNames: {$ref: "#/$defs/env_id"}
      additionalProperties: {$ref: "#/$defs/env_set_map"}
    default: {}

  scheduler_timers:
    description: >-
      `coalesce` installs peda.workflow.scheduler's workaround for Snakemake's rate-limiter
      timers (profiles/default sets it with `config:`); `snakemake` (or absent) leaves
      Snakemake's scheduler as it is, unless PEDA_COALESCE_SCHEDULER_TIMERS=1.
    enum: [coalesce, snakemake]

  seeds:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: integer, minimum: 0}

  train:
    type: object
    additionalProperties: false
    properties:
      device: {enum: [auto, cpu, cuda], default: cpu}
      resume:
        description: >-
          resume a killed training job from its checkpoint (OUT/checkpoint/); off = every
          (re)run trains from scratch
        type: boolean
        default: false
      gpu:
        description: >-
          request a `gpu` resource for the methods registered with gpu=True (the
          transformers); the slurm profile turns it into --gpus
        type: boolean
        default: false
      tensorboard:
        description: >-
          also write each run's logged losses and learning rate as TensorBoard scalars to
          OUT/tensorboard/ (`peda train --tensorboard`; needs the tensorboard package);
          train_log.csv stays the record
        type: boolean
        default: false

  eval:
    type: object
    additionalProperties: false
    required: [divisions_2obj, divisions_3obj, episodes]
    properties:
      divisions_2obj: {description: lattice step 1/N, N+1 points (paper 500), $ref: "#/$defs/count"}
      divisions_3obj: {description: "lattice step 1/N, (N+1)(N+2)/2 points (paper 24: 325)", $ref: "#/$defs/count"}
      divisions_by_env:
        description: >-
          per-environment lattice step 1/N, winning over divisions_2obj / divisions_3obj
          for that environment (B and every method evaluated on it alike)
        type: object
        propertyNames: {$ref: "#/$defs/env_id"}
        additionalProperties: {$ref: "#/$defs/count"}
        default: {}
      episodes: {description: episodes per preference (paper 5), $ref: "#/$defs/count"}
      aggregate: {enum: [median, mean], default: median}
      seed: {description: reset seed shared by every evaluation (common random numbers), type: integer, minimum: 0, default: 0}
      bf16_inference:
        description: >-
          the methods registered with bf16_inference=True (the transformers) act under bf16
          autocast (true: `peda evaluate --precision bf16`), or under bf16 where the
          evaluating machine multiplies bf16 natively (AMX, AVX512-BF16, CUDA) and in float32
          elsewhere ("auto": `--precision auto`); false: as trained
        enum: [true, false, auto]
        default: false

  threads:
    description: threads per job of each stage
    type: object
    additionalProperties: false
    default: {}
    properties:
      train_behavior: {$ref: "#/$defs/count", default: 1}
      collect: {$ref: "#/$defs/count", default: 1}
      variant: {$ref: "#/$defs/count", default: 1}
      dataset_stats: {$ref: "#/$defs/count", default: 1}
      fit_rtg: {$ref: "#/$defs/count", default: 1}
      train: {$ref: "#/$defs/count", default: 1}
      evaluate: {$ref: "#/$defs/count", default: 1}
      evaluate_behavior: {$ref: "#/$defs/count", default: 1}
      tables: {$ref: "#/$defs/count", default: 1}
      plots: {$ref: "#/$defs/count", default: 1}
      curves: {$ref: "#/$defs/count", default: 1}
      export_minari: {$ref: "#/$defs/count", default: 1}
      fit_front: {$ref: "#/$defs/count", default: 1}
      ood_evaluate: {$ref: "#/$defs/count", default: 1}
      ood_evaluate_behavior: {$ref: "#/$defs/count", default: 1}
      ood_report: {$ref: "#/$defs/count", default: 1}

  resources:
    description: memory (MB) and wall time (minutes) per job of each stage; `every_stage` fills the gaps
    type: object
    additionalProperties: false
    default: {}
    properties:
      every_stage:
        allOf: [{$ref: "#/$defs/stage_resources"}]
        default: {mem_mb: 2000, runtime: 60}
      train_behavior: {$ref: "#/$defs/stage_resources"}
      collect: {$ref: "#/$defs/stage_resources"}
      variant: {$ref: "#/$defs/stage_resources"}
      dataset_stats: {$ref: "#/$defs/stage_resources"}
      fit_rtg: {$ref: "#/$defs/stage_resources"}
      train: {$ref: "#/$defs/stage_resources"}
      evaluate: {$ref: "#/$defs/stage_resources"}
      evaluate_behavior: {$ref: "#/$defs/stage_resources"}
      tables: {$ref: "#/$defs/stage_resources"}
      plots: {$ref: "#/$defs/stage_resources"}
      curves: {$ref: "#/$defs/stage_resources"}
      export_minari: {$ref: "#/$defs/stage_resources"}
      fit_front: {$ref: "#/$defs/stage_resources"}
      ood_evaluate: {$ref: "#/$defs/stage_resources"}
      ood_evaluate_behavior: {$ref: "#/$defs/stage_resources"}
      ood_report: {$ref: "#/$defs/stage_resources"}

  slurm:
    description: >-
      where profiles/slurm submits (docs/workflow.md, "SLURM"); null = the site's default.
      Ignored by local runs.
    type: object
    additionalProperties: false
    default: {}
    properties:
      account: {description: sbatch --account, type: [string, "null"], minLength: 1, default: null}
      partition: {description: sbatch --partition of every job, type: [string, "null"], minLength: 1, default: null}
      gpu_partition:
        description: the partition of the jobs that get a GPU (train.gpu); null = `partition`
        type: [string, "null"]
        minLength: 1
        default: null
      max_runtime:
        description: >-
          minutes; the most wall time any job asks for, also when a retry raises it (many
          sites refuse jobs over 24 h; training resumes from its checkpoint, train.resume)
        $ref: "#/$defs/count"
        default: 1440
