# The CQL(P) recipe at CPU budgets: which settings buy hypervolume per CPU-second
# (docs/methods.md "Budgets"). At a few hundred steps the temperature, started at 1 and
# tuned at lr 3e-4, stays near 1, so the entropy terms can outweigh the weighted reward.
#   peda budget-study --config studies/cql_recipe/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_recipe
envs: [MO-HalfCheetah-v2, MO-Hopper-v2]
qualities: [expert]
methods: [cql_p]
archs:
  cpu: {}                                                   # config/config.yaml's method_params
  noent: {backup_entropy: false}                            # the CQL authors' backup
  alpha01_noent: {init_log_alpha: -4.6, backup_entropy: false}   # temperature from 0.01
  ema: {ema: 0.999}                                         # a weight average of the actor
  noent_ema: {backup_entropy: false, ema: 0.999}
ladder: [500, 1000, 3000]
seeds: [0]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 3, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
