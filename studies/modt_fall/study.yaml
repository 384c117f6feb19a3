# The budget study of MODT(P) where a fall ends the episode (the default run's 200 steps
# leave it far below B there): `peda budget-study --config studies/modt_fall/study.yaml`
# (docs/methods.md "Budgets"). The datasets are the default run's.
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/modt_fall
envs: [MO-Hopper-v2, MO-Walker2d-v2]
qualities: [expert]
methods: [modt_p]
archs:
  cpu: {}                                        # config/config.yaml's method_params
ladder: [1000, 3000, 10000, 30000]
seeds: [0]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 3, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
