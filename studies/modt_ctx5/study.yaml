# MODT(P) where a fall ends the episode: acting with 5 steps of context (the authors' test
# context) instead of the training context's 10, at the default's 2,000 expert steps, two
# seeds; compare studies/modt_fall_long's 2,000 rung (docs/methods.md "Budgets").
#   peda budget-study --config studies/modt_ctx5/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/modt_ctx5
envs: [MO-Hopper-v2, MO-Hopper-v3, MO-Walker2d-v2]
qualities: [expert]
methods: [modt_p]
archs:
  fall_ctx5: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, eval_context: 5}
ladder: [2000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
