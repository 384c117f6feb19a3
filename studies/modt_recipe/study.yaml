# The MODT(P) recipe where a fall ends the episode: which of the transformer's settings buy
# hypervolume per CPU-second (docs/methods.md "Budgets"). The datasets are the default run's.
#   peda budget-study --config studies/modt_recipe/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/modt_recipe
envs: [MO-Hopper-v2, MO-Walker2d-v2]
qualities: [expert]
methods: [modt_p]
archs:
  cpu: {}                                                   # config/config.yaml's method_params
  rtg: {rtg_scale: 500}                                     # return condition / horizon
  gpt2: {init: gpt2, timestep_std: 0.02}                    # GPT-2 initialisation
  gpt2_rtg: {init: gpt2, timestep_std: 0.02, rtg_scale: 500}
  gpt2_rtg_ema: {init: gpt2, timestep_std: 0.02, rtg_scale: 500, ema: 0.999}
ladder: [1000, 3000]
seeds: [0]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 3, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
