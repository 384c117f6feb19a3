# CQL(P) on Walker2d, where more steps at the CPU config do not help (studies/cql_recipe_2):
# the recipe's conservatism, its entropy backup, and pure cloning as the reference, two
# seeds (docs/methods.md "Budgets").
#   peda budget-study --config studies/cql_walker/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_walker
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [cql_p]
archs:
  cpu: {}                                   # config/config.yaml's method_params
  no_entropy: {backup_entropy: false}       # the CQL authors' backup
  conservative: {cql_alpha: 20.0}           # 4x the penalty on out-of-data actions
  clone: {bc_steps: 3000}                   # the actor only clones (critics still learn)
ladder: [500, 1500, 3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
