# PRMORL's CPU budget: its CPU sizes (config/prmorl.yaml's method_params) on the expert data
# of the six environments, two seeds (docs/methods.md "PRMORL").
#   peda budget-study prmorl --jobs 1
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/prmorl
base_config: config/prmorl.yaml
reuse: [studies/cql_recipe_2, studies/modt, studies/modt_fall, studies/modt_recipe_fall,
        studies/mlp_fall, studies/arch, studies/walker_ema]
envs: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2]
qualities: [expert]
methods: [prmorl]
archs:
  cpu: {}                                        # the base config's values
ladder: [500, 1500, 3000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 3, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
