# MODT(P) on Hopper-3obj and Walker2d (below 80 % of B at the default): a 4x larger batch
# (256) at a quarter and half of the default's 2,000 expert steps, two seeds: does a larger
# batch buy more per CPU-second at width 64? Compare studies/modt_fall_long's 2,000 rung
# (docs/methods.md "Budgets"). And does a smaller one, with more steps for the CPU-seconds?
# Compare studies/modt_cpu's lr_3e-3 (3,000 steps at 64).
#   peda budget-study --config studies/modt_batch/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/modt_batch
envs: [MO-Hopper-v3, MO-Walker2d-v2]
qualities: [expert]
methods: [modt_p]
archs:
  fall_b256: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, batch_size: 256}
  # At the Walker2d learning rate (studies/modt_cpu), a half and a quarter of the batch with
  # their own rungs: 5,000 and 10,000 steps at batch 32 cost about 1.2 and 2.4 times, at
  # batch 16 about 0.7 and 1.4 times, the CPU of the default's 3,000 steps at 64.
  b32_lr_3e-3: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                batch_size: 32, ladder: [5000, 10000]}
  b16_lr_2e-3: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.002,
                batch_size: 16, ladder: [5000, 10000]}
  b16_lr_3e-3: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                batch_size: 16, ladder: [5000, 10000]}
ladder: [500, 1000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
