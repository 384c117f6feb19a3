# CQL(P)'s conservative weight per environment as the PRMORL authors set it for their
# CQL(P) runs on D4MORL (Ant 2, HalfCheetah 10, Swimmer 1, Walker2d 10 on the expert and 20
# on the amateur data; Hopper 5, this repository's weight everywhere), against 5.
#   peda budget-study --config studies/cql_weight/study.yaml
out: studies/cql_weight
envs: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Swimmer-v2, MO-Walker2d-v2]
qualities: [expert, amateur]
methods: [cql_p]
archs:
  weight_5: {}
  prmorl_weight:
    by_env:
      MO-Ant-v2: {cql_alpha: 2.0}
      MO-HalfCheetah-v2: {cql_alpha: 10.0}
      MO-Swimmer-v2: {cql_alpha: 1.0}
      MO-Walker2d-v2: {cql_alpha: 10.0, amateur: {cql_alpha: 20.0}}
ladder: [3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}
