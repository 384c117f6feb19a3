# CQL(P) on Walker2d past 3,000 steps: studies/cql_walker finds every recipe (and the actor
# cloning only) still rising at 3,000; here the CPU config collapses with more steps, so
# also the slower actor of the CQL authors, two seeds (docs/methods.md "Budgets").
#   peda budget-study --config studies/cql_walker_long/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_walker_long
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [cql_p]
archs:
  cpu: {}                                   # config/config.yaml's method_params
  no_entropy: {backup_entropy: false}       # the CQL authors' backup
  slow_actor: {backup_entropy: false, lr: 1.0e-4}   # and the CQL authors' actor rate
ladder: [3000, 6000, 10000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
