# CQL(P) on the expert Walker2d data with the CQL authors' 10 sampled actions in the
# conservative term where the CPU config samples 4; two seeds (docs/methods.md "Budgets").
#   peda budget-study --config studies/cql_samples_walker/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_samples_walker
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [cql_p]
archs:
  samples10: {n_action_samples: 10}
ladder: [1500, 3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
