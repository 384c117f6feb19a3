# CQL(P) on the amateur Hopper data (its default recipe: no entropy in the backup) with a
# warm start that clones by likelihood alone, a temperature from 0.01, twice the conservative
# weight.
#   peda budget-study --config studies/cql_warmstart_hopper/study.yaml
out: studies/cql_warmstart_hopper
envs: [MO-Hopper-v2]
qualities: [amateur]
methods: [cql_p]
archs:
  default: {backup_entropy: false}
  clone_250: {backup_entropy: false, bc_entropy: false}
  clone_1500: {backup_entropy: false, bc_entropy: false, bc_steps: 1500}
  alpha_0.01: {backup_entropy: false, init_log_alpha: -4.60517}
  cql_10: {backup_entropy: false, cql_alpha: 10.0}
ladder: [3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
