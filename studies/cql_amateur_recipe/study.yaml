# CQL(P) and CQL on the amateur data where CQL(P) falls short of the paper (HalfCheetah,
# Hopper, Walker2d): the CQL authors' backup without the entropy term, and that with their
# actor rate, against the CPU config, two seeds (docs/methods.md "Budgets").
#   peda budget-study --config studies/cql_amateur_recipe/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_amateur_recipe
envs: [MO-HalfCheetah-v2, MO-Hopper-v2, MO-Walker2d-v2]
qualities: [amateur]
methods: [cql_p, cql]
archs:
  cpu: {}                                   # config/config.yaml's method_params
  no_entropy: {backup_entropy: false}       # the CQL authors' backup
  slow_actor: {backup_entropy: false, lr: 1.0e-4}   # and the CQL authors' actor rate
ladder: [500, 1500, 3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
