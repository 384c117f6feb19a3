# BC(P) on the expert Walker2d data with CQL(P)'s actor's view (one state) and sizes.
#   peda budget-study --config studies/bc_context/study.yaml
out: studies/bc_context
reuse: [studies/cql_walker]
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [bc_p]
archs:
  context_20: {}
  context_1: {context: 1}
  context_1_cql_sizes: {context: 1, hidden: 128}
ladder: [3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
