# CQL(P) on the amateur Hopper data, the backup without the entropy term (the default there,
# 66 % of B against the paper's 83): twice the conservative penalty, or a longer cloning
# warm start, two seeds; compare cql_amateur_recipe's `no_entropy` (docs/methods.md "Budgets").
#   peda budget-study --config studies/cql_amateur_hopper/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_amateur_hopper
envs: [MO-Hopper-v2]
qualities: [amateur]
methods: [cql_p]
archs:
  conservative: {backup_entropy: false, cql_alpha: 10.0}    # default 5
  clone_1000: {backup_entropy: false, bc_steps: 1000}       # default 250
ladder: [1500, 3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
