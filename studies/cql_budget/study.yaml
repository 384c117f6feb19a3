# CQL(P) and CQL at the CPU config (weight average of the actor) on the environments where
# more steps are the open question, two seeds, at the default run's lattice and episodes
# (docs/methods.md "Budgets").
#   peda budget-study --config studies/cql_budget/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_budget
envs: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Swimmer-v2]
qualities: [expert]
methods: [cql_p, cql]
archs:
  cpu: {}                                                   # config/config.yaml's method_params
ladder: [500, 1500, 3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
