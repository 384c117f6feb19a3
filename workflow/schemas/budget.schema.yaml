$schema: "http://json-schema.org/draft-07/schema#"
description: >-
  The budget study's config (peda budget-study; docs/methods.md "Budgets"): which runs to
  train, the step ladder, and the data and evaluation they share with the default run.
type: object
additionalProperties: false
required: [out, envs, qualities, methods, archs, ladder, seeds, plateau_fraction, data, eval]
properties:
  out: {type: string, description: "output directory (runs.jsonl, budget.md/png); B's behavior.jsonl is shared in the folder above it"}
  base_config:
    type: string
    description: "the workflow config (a path from the repository root) whose method_params give each method's base values, under archs; default config/config.yaml"
  reuse:
    type: array
    uniqueItems: true
    items: {type: string}
    description: "other studies' out directories whose runs.jsonl and behavior.jsonl records (same identity) count as stored"
  envs: {type: array, minItems: 1, uniqueItems: true, items: {type: string}}
  qualities:
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [expert, amateur]}
  methods: {type: array, minItems: 1, uniqueItems: true, items: {type: string}}
  archs:
    type: object
    minProperties: 1
    description: "name -> method config overrides (--set values) over the base config's method_params entry of the method; an optional by_env: {ENV: {key: value}} entry sets values for one of the study's envs on top, an optional ladder: [steps, ...] gives the arch's runs their own rungs in place of the study's"
    additionalProperties:
      type: object
      properties:
        ladder:
          type: array
          minItems: 1
          items: {type: integer, minimum: 1}
  ladder:
    type: array
    minItems: 1
    items: {type: integer, minimum: 1}
  seeds:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: integer, minimum: 0}
  plateau_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
  data:
    type: object
    additionalProperties: false
    required: [n_traj, dist, seed, batch_size, behavior_dir]
    properties:
      n_traj: {type: integer, minimum: 1}
      dist: {enum: [uniform, wide, narrow]}
      seed: {type: integer, minimum: 0}
      batch_size: {type: integer, minimum: 1}
      behavior_dir: {type: string}
  eval:
    type: object
    additionalProperties: false
    required: [divisions_2obj, divisions_3obj, episodes, aggregate, seed]
    properties:
      divisions_2obj: {type: integer, minimum: 1}
      divisions_3obj: {type: integer, minimum: 1}
      divisions_by_env:
        type: object
        description: "per-environment lattice step 1/N, winning over divisions_2obj / divisions_3obj (as in the default config)"
        additionalProperties: {type: integer, minimum: 1}
      episodes: {type: integer, minimum: 1}
      aggregate: {enum: [median, mean]}
      seed: {type: integer, minimum: 0}
