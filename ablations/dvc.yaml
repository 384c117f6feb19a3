# The ablation tables' stages (`dvc repro ablations/dvc.yaml`), the jobs of
# `snakemake ablations`; generated with ../dvc.yaml (same command, same rules).
# Each stage runs from the repository root (wdir), as ../dvc.yaml's do.
vars: [../config/config.yaml]
stages:
  ablation_dists_collect:
    matrix: {env: [MO-HalfCheetah-v2], quality: [amateur, expert], dist: [wide, narrow]}
    wdir: ..
    cmd: peda collect --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/collect.py, src/peda/datasets.py, src/peda/preferences.py, src/peda/behavior/ensemble.py, src/peda/behavior/policy.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      '${behavior.dir}/${item.env}/ensemble.json', '${behavior.dir}/${item.env}/policies.npz']
    params:
    - config/config.yaml: [behavior.dir, datasets.seed, datasets.batch_size]
    outs: ['data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5']
  ablation_dists_fit_rtg:
    matrix: {env: [MO-HalfCheetah-v2], quality: [amateur], dist: [wide, narrow]}
    wdir: ..
    cmd: peda fit-rtg --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/rtg.py, src/peda/datasets.py, src/peda/vocab.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_expert_${item.dist}.h5']
    params:
    - config/config.yaml: [rtg]
    outs: ['results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
  ablation_dists_evaluate_behavior:
    matrix: {env: [MO-HalfCheetah-v2], quality: [amateur], dist: [wide, narrow]}
    wdir: ..
    cmd: peda evaluate-behavior --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/behavior/policy.py, src/peda/metrics.py, src/peda/preferences.py,
      src/peda/datasets.py, src/peda/behavior/ensemble.py, src/peda/envs/__init__.py, src/peda/envs/batched.py,
      src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py,
      src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py,
      src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, '${behavior.dir}/${item.env}/ensemble.json', '${behavior.dir}/${item.env}/policies.npz',
      'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5']
    params:
    - config/config.yaml: [behavior.dir, eval]
    outs: ['results/eval/behavior/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.npz', 'results/eval/behavior/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
  ablation_dists_train_dt:
    matrix: {method: [modt_p, modt], env: [MO-HalfCheetah-v2], quality: [amateur], dist: [wide, narrow]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/dt.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.modt_p, method_env_params.modt_p, method_params.modt,
        method_env_params.modt]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  ablation_dists_evaluate_dt:
    matrix: {method: [modt_p, modt], env: [MO-HalfCheetah-v2], quality: [amateur], dist: [wide, narrow]}
    wdir: ..
    cmd: peda evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/dt.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ablation_rtg_1dim_train_dt:
    matrix: {method: [modt_p_1d, modt_1d], env: [MO-HalfCheetah-v2], quality: [expert], dist: [uniform]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/dt.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.modt_p, method_env_params.modt_p, method_params.modt,
        method_env_params.modt]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  ablation_rtg_1dim_evaluate_dt:
    matrix: {method: [modt_p_1d, modt_1d], env: [MO-HalfCheetah-v2], quality: [expert], dist: [uniform]}
    wdir: ..
    cmd: peda evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/dt.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ablation_dists_train_rvs:
    matrix: {method: [morvs_p, morvs], env: [MO-HalfCheetah-v2], quality: [amateur], dist: [wide, narrow]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/nets.py,
      src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.morvs_p, method_env_params.morvs_p, method_params.morvs,
        method_env_params.morvs]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  ablation_dists_evaluate_rvs:
    matrix: {method: [morvs_p, morvs], env: [MO-HalfCheetah-v2], quality: [amateur], dist: [wide, narrow]}
    wdir: ..
    cmd: peda evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ablation_rtg_1dim_train_rvs:
    matrix: {method: [morvs_p_1d, morvs_1d], env: [MO-HalfCheetah-v2], quality: [expert], dist: [uniform]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/nets.py,
      src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.morvs_p, method_env_params.morvs_p, method_params.morvs,
        method_env_params.morvs]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  ablation_rtg_1dim_evaluate_rvs:
    matrix: {method: [morvs_p_1d, morvs_1d], env: [MO-HalfCheetah-v2], quality: [expert], dist: [uniform]}
    wdir: ..
    cmd: peda evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ablation_dists_train_bc:
    matrix: {method: [bc_p, bc], env: [MO-HalfCheetah-v2], quality: [amateur], dist: [wide, narrow]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.bc_p, method_env_params.bc_p, method_params.bc,
        method_env_params.bc]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  ablation_dists_evaluate_bc:
    matrix: {method: [bc_p, bc], env: [MO-HalfCheetah-v2], quality: [amateur], dist: [wide, narrow]}
    wdir: ..
    cmd: peda evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ablation_dists_tables:
    wdir: ..
    cmd: peda tables --config config/config.yaml --ablation dists
    deps: [src/peda/report/tables.py, src/peda/report/following.py, src/peda/report/cli.py, src/peda/anchors.py,
      src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/vocab.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, 'results/eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_wide',
      'results/eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_narrow', 'results/eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_wide', 'results/eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_narrow',
      'results/eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_wide',
      'results/eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_narrow', 'results/eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/eval/modt/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_wide', 'results/eval/modt/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_narrow',
      'results/eval/modt/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_wide',
      'results/eval/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_narrow', 'results/eval/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/eval/bc/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_wide', 'results/eval/bc/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_narrow',
      'results/eval/bc/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_wide.json',
      'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_wide.npz', 'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_narrow.json',
      'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_narrow.npz', 'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.npz']
    params:
    - config/config.yaml: [seeds, datasets.n_traj]
    outs: [results/ablations/dists]
  ablation_rtg_1dim_tables:
    wdir: ..
    cmd: peda tables --config config/config.yaml --ablation rtg_1dim
    deps: [src/peda/report/tables.py, src/peda/report/following.py, src/peda/report/cli.py, src/peda/anchors.py,
      src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/vocab.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, 'results/eval/modt_p_1d/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p_1d/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/eval/modt_1d/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_1d/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/eval/modt/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.npz']
    params:
    - config/config.yaml: [seeds, datasets.n_traj]
    outs: [results/ablations/rtg_1dim]
