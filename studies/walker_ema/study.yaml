# MO-Walker2d-v2 expert, the one environment where the default run's MORvS(P) (86.9 % of B,
# 30,000 steps, `ema: 0.999`) and BC(P) (68.5 %, 10,000 steps) stay below targets of 90 / 70 %
# targets: does a longer weight average or a smaller lr buy at the same budgets what
# 100,000 steps buy (studies/walker_long)? Seeds 3-5, not the default run's 0-2, so the
# choice is not made on the seeds the tables report. Scored on the default run's Walker2d
# lattice (101 x 3). `peda budget-study --config studies/walker_ema/study.yaml --jobs 2`
# (docs/methods.md "Budgets"). The datasets are the default run's.
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/walker_ema
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [morvs_p, bc_p]
archs:
  cpu_ema: {ema: 0.999}                          # the default run's choice on this env
  cpu_ema_slow: {ema: 0.9998}                    # a ~5,000-step average instead of ~1,000
  cpu_ema_lr: {ema: 0.999, lr: 0.0005}           # half the CPU config's lr
ladder: [10000, 30000]
seeds: [3, 4, 5]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, divisions_by_env: {MO-Walker2d-v2: 100},
       episodes: 3, aggregate: median, seed: 0}
