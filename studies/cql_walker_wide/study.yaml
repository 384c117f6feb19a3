# CQL(P) on Walker2d: is the CPU config's 128-wide network what holds it at ~35 % of B?
# Pure cloning in that actor reaches only 36 % by 3,000 steps (studies/cql_walker), where
# BC(P) (256 wide) reaches ~70 %: the twice-wider network of the paper, with and without
# the actor cloning throughout, two seeds (docs/methods.md "Budgets").
#   peda budget-study --config studies/cql_walker_wide/study.yaml --jobs 2
# Schema: workflow/schemas/budget.schema.yaml.
out: studies/cql_walker_wide
envs: [MO-Walker2d-v2]
qualities: [expert]
methods: [cql_p]
archs:
  clone: {bc_steps: 6000}                   # the CPU config's actor, cloning throughout
  wide: {hidden: 256}                       # the paper's width, actor and critics
  wide_clone: {hidden: 256, bc_steps: 6000} # that width, cloning throughout
ladder: [1500, 3000, 6000]
seeds: [0, 1]
plateau_fraction: 0.95
data: {n_traj: 200, dist: uniform, seed: 0, batch_size: 64, behavior_dir: data/behavior}
eval: {divisions_2obj: 40, divisions_3obj: 8, episodes: 2, aggregate: median, seed: 0,
       divisions_by_env: {MO-Walker2d-v2: 100}}   # the default run's lattice
