# The architecture side of the budget study: `peda budget-study --config studies/arch/study.yaml`
# (docs/methods.md "Budgets"). The CPU config against the same with a moving average of the
# weights (`ema`) and against the paper's network (width 512, dropout 0.1, lr 1e-4), on the
# expert data of the environments whose episodes end on a fall.
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/arch
reuse: [studies/mlp_fall]                  # the `cpu` runs are studies/mlp_fall/study.yaml's
envs: [MO-Hopper-v2, MO-Walker2d-v2, MO-Hopper-v3]
qualities: [expert]
methods: [morvs_p, bc_p]
archs:
  cpu: {}                                        # config/config.yaml's method_params
  cpu_ema: {ema: 0.999}                          # + a moving average of the weights
  paper: {hidden: 512, dropout: 0.1, lr: 1.0e-4} # the paper's network and learning rate
ladder: [1000, 3000, 10000, 30000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
# Denser than the default run's lattice, so the lattice does not cap the curves.
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 3, aggregate: median, seed: 0}
