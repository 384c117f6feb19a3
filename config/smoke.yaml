# Smoke config: every stage of the default DAG at toy size, in a few minutes (CI).
#   snakemake --profile profiles/smoke
# Two environments (one with 3 objectives), two methods, one seed.

envs: [MO-Swimmer-v2, MO-Hopper-v3]

behavior:
  dir: data/behavior
  retrain:
    out: data/behavior_retrained
    work_dir: data/behavior_train
    steps_per_weight: null
    round_steps: null
    snapshot_every: null

datasets:
  n_traj: 10
  qualities: [expert, amateur]
  dists: [uniform]
  variants: [shattered]        # one variant kind exercises the stage
  seed: 0
  batch_size: 16

rtg:
  fit_on: expert
  best_fraction: null

methods: [morvs_p, bc_p]

method_params:
  morvs_p: {steps: 20, hidden: 256, dropout: 0.0, lr: 0.001, log_every: 5}
  bc_p: {steps: 20, hidden: 64, dropout: 0.0, lr: 0.001, warmup_steps: 20, log_every: 5}
method_env_params: {}

seeds: [0]

train:
  device: cpu
  resume: false
  gpu: false

eval:
  divisions_2obj: 4             # 5 points
  divisions_3obj: 2             # 6 points
  episodes: 1
  aggregate: median
  seed: 0

resources:
  every_stage: {mem_mb: 1000, runtime: 10}
