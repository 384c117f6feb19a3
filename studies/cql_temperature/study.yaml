# CQL(P)'s temperature on the expert Walker2d data: alpha starts at 1 and its learning rate
# moves log(alpha) by ~1e-4 a step, so in a few thousand steps the entropy bonus keeps
# outweighing the likelihood (cloning) and Q (after it) terms.
#   peda budget-study --config studies/cql_temperature/study.yaml
out: studies/cql_temperature
reuse: [studies/cql_walker]
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [cql_p]
archs:
  cpu: {}
  alpha_0.1: {init_log_alpha: -2.302585}
  alpha_0.01: {init_log_alpha: -4.605170}
  alpha_0: {init_log_alpha: -10.0}
  alpha_0.01_cql_10: {init_log_alpha: -4.605170, cql_alpha: 10.0}
ladder: [500, 1500, 3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
