# Why CQL(P)'s actor clones the expert Walker2d data worse than BC(P) does: the actor's
# cloning phase alone, with and without the entropy term of its loss.
#   peda budget-study --config studies/cql_clone/study.yaml
out: studies/cql_clone
reuse: [studies/cql_walker]
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [cql_p]
archs:
  clone: {bc_steps: 3000}
  clone_no_entropy: {bc_steps: 3000, init_log_alpha: -10.0}
ladder: [3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
