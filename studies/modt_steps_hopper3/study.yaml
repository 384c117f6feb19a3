# MODT(P) on the expert Hopper-3obj data at the modt_cpu learning rate (5e-3): the steps
# between modt_lr_hopper3's two rungs (6,000 and 9,000), on the default run's three seeds,
# evaluated in float32.
#   peda budget-study --config studies/modt_steps_hopper3/study.yaml --jobs 2
out: studies/modt_steps_hopper3
envs: [MO-Hopper-v3]
qualities: [expert]
methods: [modt_p]
archs:
  lr_5e-3: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.005}
ladder: [6000, 7000, 7500, 8000]
seeds: [0, 1, 2]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
