# CQL(P) on the amateur Hopper and Walker2d data, the backup without the entropy term, past
# the 3,000 steps where cql_amateur_recipe's curves still rise, two seeds (docs/methods.md
# "Budgets").
#   peda budget-study --config studies/cql_amateur_long/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_amateur_long
envs: [MO-Hopper-v2, MO-Walker2d-v2]
qualities: [amateur]
methods: [cql_p]
archs:
  no_entropy: {backup_entropy: false}       # the default's amateur recipe there
ladder: [3000, 4500, 6000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
