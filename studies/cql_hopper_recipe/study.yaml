# CQL(P) on the amateur Hopper data (its default recipe: no entropy in the backup, 3,000
# steps), each knob of the recipe moved once: a smaller conservative weight (the amateur
# data cover more of the action space, so the penalty may hold the actor back more than it
# protects the critic), the entropy term back in the backup, twice the width, the actor's
# and the critics' learning rates, and the last iterate instead of the weight average.
#   peda budget-study --config studies/cql_hopper_recipe/study.yaml --jobs 2
out: studies/cql_hopper_recipe
envs: [MO-Hopper-v2]
qualities: [amateur]
methods: [cql_p]
archs:
  default: {backup_entropy: false}
  cql_2: {backup_entropy: false, cql_alpha: 2.0}
  cql_1: {backup_entropy: false, cql_alpha: 1.0}
  entropy_backup: {backup_entropy: true}
  hidden_256: {backup_entropy: false, hidden: 256}
  actor_lr_3e-4: {backup_entropy: false, lr: 0.0003}
  critic_lr_3e-3: {backup_entropy: false, critic_lr: 0.003}
  last_iterate: {backup_entropy: false, ema: 0.0}
ladder: [1500, 3000]
seeds: [0, 1, 2]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
