# MODT(P) where it misses the paper most (expert Hopper-3obj and Walker2d): the fall recipe
# with the paper's dropout 0.1 (the CPU config trains without), against the same recipe
# without it (studies/modt_fall_long's runs, read through `reuse:`). 200 trajectories are
# ~50 passes of the data at 8,000 steps, where a regulariser may matter (docs/methods.md "Budgets").
#   peda budget-study --config studies/modt_dropout/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/modt_dropout
reuse: [studies/modt_fall_long]
envs: [MO-Hopper-v3, MO-Walker2d-v2]
qualities: [expert]
methods: [modt_p]
archs:
  fall: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999}   # the default's fall recipe
  fall_dropout: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, dropout: 0.1}
ladder: [2000, 3500, 5000, 8000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
