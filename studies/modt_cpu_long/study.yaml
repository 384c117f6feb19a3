# MODT(P) where a fall ends the episode with the learning rate the modt_cpu study found best
# per environment (expert Hopper-3obj 5e-3, Walker2d 3e-3), from 3,000 to 6,000 steps.
#   peda budget-study --config studies/modt_cpu_long/study.yaml --jobs 2
out: studies/modt_cpu_long
envs: [MO-Hopper-v3, MO-Walker2d-v2]
qualities: [expert]
methods: [modt_p]
archs:
  fall_lr:
    init: gpt2
    timestep_std: 0.02
    rtg_scale: 500
    ema: 0.999
    by_env:
      MO-Hopper-v3: {lr: 0.005}
      MO-Walker2d-v2: {lr: 0.003}
ladder: [3000, 6000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
