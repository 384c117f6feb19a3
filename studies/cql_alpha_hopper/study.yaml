# CQL(P) on the amateur Hopper data (its default recipe: no entropy in the backup, 3,000
# steps) at a smaller conservative weight than the default 5: the amateur data covers more
# of the action space, so the penalty on actions outside it may hold the actor back more
# than it protects the critic.
#   peda budget-study --config studies/cql_alpha_hopper/study.yaml --jobs 2
out: studies/cql_alpha_hopper
envs: [MO-Hopper-v2]
qualities: [amateur]
methods: [cql_p]
archs:
  default: {backup_entropy: false}
  cql_2: {backup_entropy: false, cql_alpha: 2.0}
  cql_1: {backup_entropy: false, cql_alpha: 1.0}
ladder: [1500, 3000]
seeds: [0, 1, 2]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
