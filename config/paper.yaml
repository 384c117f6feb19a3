# The paper's scale (for a GPU machine or a cluster: profiles/slurm):
# 6 envs x {expert, amateur} x {High-H, Med-H, Low-H} = 36 datasets of 50,000 trajectories,
# the eight methods with Appendix E's sizes and training steps, 3 seeds, the
# full evaluation lattice (501 points for 2 objectives, 325 for 3) with 5 episodes each.

envs: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2]

behavior:
  dir: data/behavior
  retrain:
    out: data/behavior_retrained
    work_dir: data/behavior_train
    steps_per_weight: null
    round_steps: null
    snapshot_every: null

datasets:
  n_traj: 50000
  qualities: [expert, amateur]
  dists: [uniform, wide, narrow]
  variants: []
  seed: 0
  batch_size: 256

rtg:
  fit_on: expert
  best_fraction: null

methods: [modt_p, modt, morvs_p, morvs, bc_p, bc, cql_p, cql]

# The methods' config dataclass defaults are Appendix E's (width 512, 3 layers, batch 64,
# MORvS / BC 200K steps, the warm-ups); only MODT's steps are per environment (Appendix E
# "Training Steps"). A 1-dim RTG twin trains with its vector-RTG method's entries.
method_params: {}
method_env_params:
  modt_p:
    MO-Ant-v2: {steps: 20000}
    MO-HalfCheetah-v2: {steps: 80000}
    MO-Hopper-v2: {steps: 400000}
    MO-Hopper-v3: {steps: 400000}
    MO-Swimmer-v2: {steps: 260000}
    MO-Walker2d-v2: {steps: 360000}
  modt:
    MO-Ant-v2: {steps: 20000}
    MO-HalfCheetah-v2: {steps: 80000}
    MO-Hopper-v2: {steps: 400000}
    MO-Hopper-v3: {steps: 400000}
    MO-Swimmer-v2: {steps: 260000}
    MO-Walker2d-v2: {steps: 360000}

# The paper's ablation tables (`snakemake ablations`, docs/workflow.md "Ablations"): the main
# grid already has every dist, so only the 1-dim RTG twins train for them.
ablations:
  dists:                        # Table "wide_narrow"
    envs: [MO-HalfCheetah-v2]
    qualities: [amateur]
    dists: [wide, narrow]
    methods: [modt_p, morvs_p, bc_p, modt, morvs, bc]
  rtg_1dim:                     # Table "final_rtg_exp"
    envs: [MO-HalfCheetah-v2]
    qualities: [expert]
    dists: [uniform]
    methods: [modt_p_1d, morvs_p_1d, modt_1d, morvs_1d]

seeds: [0, 1, 2]

train:
  device: auto
  resume: true                  # long jobs resume after a preemption or time limit
  gpu: true                     # the transformers (gpu=True in their rule files) ask for one

eval:
  divisions_2obj: 500
  divisions_3obj: 24
  episodes: 5
  aggregate: median
  seed: 0

threads:
  collect: 4
  variant: 1
  dataset_stats: 1
  fit_rtg: 1
  train: 4
  evaluate: 4
  evaluate_behavior: 4
  tables: 1
  plots: 1

# Per job, first attempt; a retry asks for twice as much memory and time (then 3x), time
# capped at slurm.max_runtime. Training resumes from its checkpoint after a time limit.
resources:
  every_stage: {mem_mb: 4000, runtime: 120}
  train_behavior: {mem_mb: 4000, runtime: 1440}   # one PPO ensemble: hours; resumes from work_dir
  collect: {mem_mb: 16000, runtime: 720}
  variant: {mem_mb: 16000, runtime: 60}
  dataset_stats: {mem_mb: 32000, runtime: 240}
  fit_rtg: {mem_mb: 16000, runtime: 60}
  train: {mem_mb: 32000, runtime: 1440}
  evaluate: {mem_mb: 8000, runtime: 720}
  evaluate_behavior: {mem_mb: 8000, runtime: 720}

# Where profiles/slurm submits; null = the site's default (docs/workflow.md, "SLURM").
slurm:
  account: null                 # e.g. myproject, if the site requires one
  partition: null               # every job; null = the site's default partition
  gpu_partition: null           # the transformers' jobs (train.gpu); null = partition
  # max_runtime: minutes any job may ask for, also on retries (default 24 h, which most
  # sites accept)
