# CQL(P) on the expert Walker2d data with a warm start that clones by likelihood alone
# (bc_entropy: false), then Q-learning for the rest of the run, at the default temperature
# and at 0.01, with the default and a larger conservative weight.
#   peda budget-study --config studies/cql_warmstart/study.yaml
out: studies/cql_warmstart
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [cql_p]
archs:
  clone_250: {bc_entropy: false}
  clone_1500: {bc_entropy: false, bc_steps: 1500}
  clone_1500_cql_10: {bc_entropy: false, bc_steps: 1500, cql_alpha: 10.0}
  clone_2500: {bc_entropy: false, bc_steps: 2500}
  clone_2500_alpha_0.01: {bc_entropy: false, bc_steps: 2500, init_log_alpha: -4.60517}
  clone_2500_alpha_0.01_cql_20: {bc_entropy: false, bc_steps: 2500, init_log_alpha: -4.60517,
                                 cql_alpha: 20.0}
ladder: [1500, 3000]
seeds: [0, 1, 2]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
