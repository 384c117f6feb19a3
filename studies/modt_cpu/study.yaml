# MODT(P) where a fall ends the episode (expert Hopper-3obj and Walker2d): what a run of
# 3,000 steps learns with a cosine learning-rate decay (and with it a shorter context), twice
# the width, two to five times the learning rate (and the paper's dropout with it), and at
# three times the learning rate a looser gradient clip, a longer warm-up, two layers
# instead of three, the RTG averaged over the steps left (as MORvS's), a tenth or ten times
# the weight decay, or four attention heads, measured
# against its training CPU-seconds.
#   peda budget-study --config studies/modt_cpu/study.yaml
out: studies/modt_cpu
envs: [MO-Hopper-v3, MO-Walker2d-v2]
qualities: [expert]
methods: [modt_p]
archs:
  fall: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999}
  cosine: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr_schedule: cosine}
  cosine_context_5: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999,
                     lr_schedule: cosine, context: 5, eval_context: 5}
  width_128: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, hidden: 128,
              n_inner: 512}
  lr_2e-3: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.002}
  lr_3e-3: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003}
  lr_5e-3: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.005}
  lr_3e-3_dropout_0.1: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                        dropout: 0.1}
  width_128_lr_2e-3: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, hidden: 128,
                      n_inner: 512, lr: 0.002}
  lr_3e-3_clip_1: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                   grad_clip: 1.0}
  lr_3e-3_warmup_300: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                       warmup_steps: 300}
  lr_3e-3_layers_2: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                     n_layer: 2}
  lr_3e-3_rtg_average: {init: gpt2, timestep_std: 0.02, ema: 0.999, lr: 0.003, rtg_average: true}
  lr_3e-3_wd_1e-4: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                    weight_decay: 0.0001}
  lr_3e-3_wd_1e-2: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                    weight_decay: 0.01}
  lr_3e-3_heads_4: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999, lr: 0.003,
                    n_head: 4}
ladder: [3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
