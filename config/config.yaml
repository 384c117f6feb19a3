# The default config: the whole benchmark at CPU size on 2 cores (the latest run's time:
# docs/results.md).
#   snakemake --cores 2 results/tables        (or: dvc repro)
# Every key: docs/reference/config.md. Where each budget comes from: docs/decisions.md
# (the budget studies, studies/README.md).
# config/paper.yaml has the paper's scale.

envs: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2]

behavior:
  dir: data/behavior            # the shipped PPO ensembles the datasets are collected with
  retrain:                      # only for the explicit target `snakemake train_behavior`
    out: data/behavior_retrained
    work_dir: data/behavior_train
    steps_per_weight: null      # env steps per preference; null: the per-env defaults
    round_steps: null           # env steps per resumable round; null: the default
    snapshot_every: null        # env steps between archived snapshots; null: the default

datasets:
  n_traj: 200                   # trajectories per dataset (paper 50,000)
  qualities: [expert, amateur]
  dists: [uniform]              # High-H; `wide` / `narrow` are Med-H / Low-H
  variants: [shattered, trimmed] # MODULI's Shattered / Narrow (data, dataset table; `ood` below)
  seed: 0                       # collection seed
  batch_size: 64                # episodes stepped together while collecting

rtg:
  fit_on: expert                # which quality's regressor gives the targets (paper: expert)
  best_fraction: null           # fit on the best fraction per preference bin; null: all

methods: [modt_p, modt, morvs_p, morvs, bc_p, bc, cql_p, cql]

# A training job's hyperparameters come from three layers, each winning over the one before:
# the method's config dataclass (the paper's values, Appendix E), its `method_params` entry
# here, and its `method_env_params` entry for the dataset's environment, whose `expert:` /
# `amateur:` entry wins on that quality's data. A 1-dim RTG twin (modt_p_1d, ...) trains with
# its vector-RTG method's entries. `peda check-config --show` prints every job's values and
# the layer each comes from (docs/methods.md "Budgets" gives the studies behind them).
method_params:
  # A transformer step costs ~B*K*hidden^2: width 64 (n_inner 4x the width, as at 512),
  # K = 10, a few hundred steps with a proportionally short warm-up and a larger lr, no
  # dropout (short runs underfit, and dropout makes every step dearer). Paper 20K-400K steps.
  modt_p: {steps: 200, hidden: 64, n_inner: 256, context: 10, eval_context: 10, dropout: 0.0,
           lr: 0.001, warmup_steps: 20}
  modt: {steps: 200, hidden: 64, n_inner: 256, context: 10, eval_context: 10, dropout: 0.0,
         lr: 0.001, warmup_steps: 20}
  # Few steps need a larger lr; short runs underfit, so no dropout. Paper 200K steps.
  morvs_p: {steps: 1000, hidden: 256, dropout: 0.0, lr: 0.001}
  morvs: {steps: 1000, hidden: 256, dropout: 0.0, lr: 0.001}
  bc_p: {steps: 1000, hidden: 256, dropout: 0.0, lr: 0.001, warmup_steps: 20}
  bc: {steps: 1000, hidden: 256, dropout: 0.0, lr: 0.001, warmup_steps: 20}
  # Q-learning cannot converge in a few hundred steps: the first half clone the data actions,
  # and at lr 1e-3 the last iterate is noisy, so the artifact keeps a weight average (ema).
  cql_p: {steps: 500, batch_size: 64, hidden: 128, lr: 0.001, critic_lr: 0.001,
          alpha_lr: 0.0003, n_action_samples: 4, bc_steps: 250, ema: 0.999}
  cql: {steps: 500, batch_size: 64, hidden: 128, lr: 0.001, critic_lr: 0.001,
        alpha_lr: 0.0003, n_action_samples: 4, bc_steps: 250, ema: 0.999}
method_env_params:
  morvs_p:
    MO-Hopper-v2: {steps: 30000, ema: 0.999, amateur: {steps: 10000}}
    MO-Hopper-v3: {steps: 10000, ema: 0.999}
    MO-Walker2d-v2: {steps: 30000, ema: 0.999, amateur: {steps: 10000}}
  morvs:
    MO-Hopper-v2: {steps: 30000, ema: 0.999, amateur: {steps: 10000}}
    MO-Hopper-v3: {steps: 10000, ema: 0.999}
    MO-Walker2d-v2: {steps: 30000, ema: 0.999, amateur: {steps: 10000}}
  bc_p:
    MO-Hopper-v2: {steps: 3000, ema: 0.999, amateur: {steps: 10000}}
    MO-Hopper-v3: {steps: 3000, ema: 0.999, amateur: {steps: 10000}}
    MO-Walker2d-v2: {steps: 10000, ema: 0.999}
  bc:
    MO-Hopper-v2: {steps: 3000, ema: 0.999, amateur: {steps: 10000}}
    MO-Hopper-v3: {steps: 3000, ema: 0.999, amateur: {steps: 10000}}
    MO-Walker2d-v2: {steps: 10000, ema: 0.999}
  # On the falling walkers: GPT-2's initialisation, the RTG / horizon and a weight average
  # (the MODT recipe study); on the expert Hopper data the MODT(P) step study's budget; on
  # the expert Hopper-3obj and Walker2d data the learning rate per CPU-second of the
  # modt_cpu and modt_cpu_long studies (Hopper-3obj's steps: modt_steps_hopper3).
  modt_p:
    MO-Ant-v2: {steps: 1000}
    MO-HalfCheetah-v2: {steps: 500}
    MO-Hopper-v2: {steps: 1000, init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999,
                   expert: {steps: 3500}}
    MO-Hopper-v3: {steps: 1000, init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999,
                   expert: {steps: 7000, lr: 0.005}}
    MO-Walker2d-v2: {steps: 1000, init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999,
                     expert: {steps: 3000, lr: 0.003}}
  # MODT(P)'s recipe, 2,000 steps on the expert data (the MODT recipe study's 95 % rule).
  modt:
    MO-Ant-v2: {steps: 1000}
    MO-HalfCheetah-v2: {steps: 500}
    MO-Hopper-v2: {steps: 1000, init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999,
                   expert: {steps: 2000}}
    MO-Hopper-v3: {steps: 1000, init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999,
                   expert: {steps: 2000}}
    MO-Walker2d-v2: {steps: 1000, init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999,
                     expert: {steps: 2000}}
  # The CQL budget studies (expert and amateur); on the amateur HalfCheetah, Hopper and
  # Walker2d data without the backup's entropy term (the CQL amateur recipe study); on the
  # expert Walker2d data a likelihood-only warm start, then Q-learning from a temperature of
  # 0.01 (log 0.01) at twice the conservative weight (the cql_warmstart study).
  cql_p:
    MO-Ant-v2: {steps: 3000}
    MO-HalfCheetah-v2: {expert: {steps: 3000}, amateur: {steps: 3000, backup_entropy: false}}
    MO-Hopper-v2: {amateur: {steps: 3000, backup_entropy: false}}
    MO-Walker2d-v2: {amateur: {steps: 3000, backup_entropy: false},
                     expert: {steps: 3000, bc_entropy: false, bc_steps: 2500,
                              init_log_alpha: -4.60517, cql_alpha: 20.0}}
  cql:
    MO-Ant-v2: {steps: 3000}
    MO-HalfCheetah-v2: {expert: {steps: 3000}, amateur: {steps: 1500}}
    MO-Swimmer-v2: {expert: {steps: 3000}}

# The paper's ablation tables: `snakemake --cores 2 ablations` -> results/ablations/{name}/
# (not part of `all`), at the main grid's budgets.
ablations:
  dists:                        # paper Table "wide_narrow": High-H / Med-H / Low-H
    envs: [MO-HalfCheetah-v2]
    qualities: [amateur]
    dists: [wide, narrow]
    methods: [modt_p, morvs_p, bc_p, modt, morvs, bc]
  rtg_1dim:                     # paper Table "final_rtg_exp": vector vs 1-dim RTG
    envs: [MO-HalfCheetah-v2]
    qualities: [expert]
    dists: [uniform]
    methods: [modt_p_1d, morvs_p_1d, modt_1d, morvs_1d]

# Out-of-distribution preferences at MODULI's breadth: `snakemake --cores 2 ood` ->
# results/ood/ (not part of `all`): the methods trained on the shattered / trimmed variants
# (trimmed is MODULI's Narrow), evaluated on the full lattice; HV, sparsity and RD against
# the front approximator of each complete dataset (docs/evaluation.md).
ood:
  envs: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2]
  qualities: [expert, amateur]
  methods: [modt_p, morvs_p, bc_p, cql_p]
  variants: [shattered, trimmed]
  front: {steps: 5000}          # MODULI 100,000; the fit-error measurement: docs/evaluation.md
  # Its own lattice (results/ood_eval/, every run of the target): 1/40 and 1/8 leave no
  # lattice point OOD on Hopper-3obj and one on Hopper; the counts and cost: docs/evaluation.md.
  eval: {divisions_2obj: 200, divisions_3obj: 24}   # MODULI 1/500 and 1/24; episodes: eval's

seeds: [0, 1, 2]

train:
  device: cpu                   # cpu or cuda
  resume: false                 # continue from a run's checkpoint
  gpu: false                    # request a GPU for the methods that want one (cluster)

eval:
  divisions_2obj: 40            # preference lattice step 1/40: 41 points (paper 1/500)
  divisions_3obj: 8             # 1/8: 45 points (paper 1/24)
  divisions_by_env: {MO-Walker2d-v2: 100}   # Walker2d's walkers fall at scattered preferences
  episodes: 2                   # roll-outs per point (paper 5); 3 moves the shares by ~1 point
  aggregate: median             # per-point aggregate of the episodes (median or mean)
  seed: 0                       # evaluation reset seed
  bf16_inference: false         # float32 on every host, whether or not its CPU has bf16

threads:                        # torch threads per job
  collect: 1
  train: 1
  evaluate: 1
  evaluate_behavior: 1

resources:                      # per-job requests (cluster profiles); mem in MB, runtime in min
  every_stage: {mem_mb: 2000, runtime: 30}
  train_behavior: {mem_mb: 4000, runtime: 1440}   # resumes from work_dir
