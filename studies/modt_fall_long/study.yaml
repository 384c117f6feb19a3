# MODT(P) where a fall ends the episode, past the default's 2,000 expert steps: how far the
# fall recipe climbs with more steps, two seeds (docs/methods.md "Budgets").
#   peda budget-study --config studies/modt_fall_long/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/modt_fall_long
envs: [MO-Hopper-v2, MO-Hopper-v3, MO-Walker2d-v2]
qualities: [expert]
methods: [modt_p]
archs:
  fall: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999}   # the default's fall recipe
ladder: [2000, 3500, 5000, 8000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
