# CQL(P) steps on the amateur data at the CPU config, where 500 steps leave it furthest
# below the paper, two seeds (docs/methods.md "Budgets").
#   peda budget-study --config studies/cql_amateur/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_amateur
envs: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2]
qualities: [amateur]
methods: [cql_p]
archs:
  cpu: {}                                   # config/config.yaml's method_params
ladder: [500, 1500, 3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
