# The amateur side of the budget study: `peda budget-study --config studies/amateur/study.yaml`
# (docs/methods.md "Budgets"). The default config's budgets on the fall environments come
# from the expert data (studies/arch/study.yaml, arch `cpu_ema`); this asks whether the
# amateur data reach their plateau sooner, with the same recipe (the CPU config + ema).
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/amateur
reuse: [studies/mlp_fall]                  # the behaviour results (B) of the amateur data
envs: [MO-Hopper-v2, MO-Walker2d-v2, MO-Hopper-v3]
qualities: [amateur]
methods: [morvs_p, bc_p]
archs:
  cpu_ema: {ema: 0.999}               # the default config's recipe on these environments
ladder: [3000, 10000, 30000]
seeds: [0, 1, 2, 3]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
# The default config's lattice, Walker2d's 101 points included: on 41 x 3 the Walker2d rungs
# hid a gap that the default run's 101 x 3 shows (README, "Measured").
eval: {divisions_2obj: 40, divisions_3obj: 8, divisions_by_env: {MO-Walker2d-v2: 100},
       episodes: 3, aggregate: median, seed: 0}
