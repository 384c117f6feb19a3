# The budget study of MODT(P) where it forgives sloppy actions (Ant, HalfCheetah, Swimmer):
# `peda budget-study --config studies/modt/study.yaml` (docs/methods.md "Budgets"). The
# datasets are the default run's. Schema: workflow/schemas/budget.schema.yaml.
out: studies/modt
envs: [MO-Ant-v2, MO-HalfCheetah-v2]
qualities: [expert]
methods: [modt_p]
archs:
  cpu: {}                                        # config/config.yaml's method_params
ladder: [200, 500, 1000]
seeds: [0]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 3, aggregate: median, seed: 0}
