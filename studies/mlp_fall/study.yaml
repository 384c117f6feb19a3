# The budget study: `peda budget-study --config studies/mlp_fall/study.yaml` (docs/methods.md
# "Budgets"). HV share of B against training steps for the methods and environments whose
# default budgets are in question (episodes there end on a fall); the datasets are the
# default run's (same n_traj, dist, seed). Schema: workflow/schemas/budget.schema.yaml.
out: studies/mlp_fall
envs: [MO-Hopper-v2, MO-Walker2d-v2, MO-Hopper-v3]
qualities: [expert, amateur]
methods: [morvs_p, bc_p]
archs:
  cpu: {}                                        # config/config.yaml's method_params
ladder: [1000, 3000, 10000, 30000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
# Denser than the default run's lattice, so the lattice does not cap the curves.
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 3, aggregate: median, seed: 0}
