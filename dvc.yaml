# Generated from config/config.yaml by `peda dvc-yaml --config config/config.yaml --out dvc.yaml`.
# Values live in the config (vars:); regenerate only when the DAG's shape changes
# (methods, envs, qualities, dists, variants, the config keys set), which
# `peda dvc-yaml --check` and tests/test_workflow.py check.
vars: [config/config.yaml]
stages:
  collect:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda collect --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/collect.py, src/peda/datasets.py, src/peda/preferences.py, src/peda/behavior/ensemble.py, src/peda/behavior/policy.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      '${behavior.dir}/${item.env}/ensemble.json', '${behavior.dir}/${item.env}/policies.npz']
    params:
    - config/config.yaml: [behavior.dir, datasets.seed, datasets.batch_size]
    outs: ['data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5']
  variant:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}', kind: '${datasets.variants}'}
    cmd: peda variant --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/variants.py, src/peda/datasets.py, src/peda/vocab.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5']
    outs: ['data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.h5']
  dataset_stats:
    cmd: peda dataset-stats --config config/config.yaml
    deps: [src/peda/report/dataset_stats.py, src/peda/datasets.py, src/peda/envs/__init__.py, src/peda/envs/batched.py,
      src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py,
      src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py,
      src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, 'data/d4morl/MO-Ant-v2/MO-Ant-v2_${datasets.n_traj}_expert_uniform.h5',
      'data/d4morl/MO-Ant-v2/MO-Ant-v2_${datasets.n_traj}_amateur_uniform.h5', 'data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.h5',
      'data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.h5', 'data/d4morl/MO-Hopper-v2/MO-Hopper-v2_${datasets.n_traj}_expert_uniform.h5',
      'data/d4morl/MO-Hopper-v2/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform.h5', 'data/d4morl/MO-Hopper-v3/MO-Hopper-v3_${datasets.n_traj}_expert_uniform.h5',
      'data/d4morl/MO-Hopper-v3/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform.h5', 'data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform.h5',
      'data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform.h5', 'data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform.h5',
      'data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform.h5', 'data/d4morl/MO-Ant-v2/MO-Ant-v2_${datasets.n_traj}_expert_uniform_shattered.h5',
      'data/d4morl/MO-Ant-v2/MO-Ant-v2_${datasets.n_traj}_expert_uniform_trimmed.h5', 'data/d4morl/MO-Ant-v2/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_shattered.h5',
      'data/d4morl/MO-Ant-v2/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_trimmed.h5', 'data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_shattered.h5',
      'data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_trimmed.h5', 'data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_shattered.h5',
      'data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_trimmed.h5', 'data/d4morl/MO-Hopper-v2/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_shattered.h5',
      'data/d4morl/MO-Hopper-v2/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_trimmed.h5', 'data/d4morl/MO-Hopper-v2/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_shattered.h5',
      'data/d4morl/MO-Hopper-v2/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_trimmed.h5', 'data/d4morl/MO-Hopper-v3/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_shattered.h5',
      'data/d4morl/MO-Hopper-v3/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_trimmed.h5', 'data/d4morl/MO-Hopper-v3/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_shattered.h5',
      'data/d4morl/MO-Hopper-v3/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_trimmed.h5', 'data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_shattered.h5',
      'data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_trimmed.h5', 'data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_shattered.h5',
      'data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_trimmed.h5', 'data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_shattered.h5',
      'data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_trimmed.h5', 'data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_shattered.h5',
      'data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_trimmed.h5']
    params:
    - config/config.yaml: [datasets.variants]
    outs: [results/dataset_stats]
  fit_rtg:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda fit-rtg --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/rtg.py, src/peda/datasets.py, src/peda/vocab.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_expert_${item.dist}.h5']
    params:
    - config/config.yaml: [rtg]
    outs: ['results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
  train_modt_p:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda train --config config/config.yaml --method modt_p --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/dt.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.modt_p, method_env_params.modt_p]
    outs:
    - results/models/modt_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  evaluate_modt_p:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda evaluate --config config/config.yaml --method modt_p --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/dt.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/modt_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/modt_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  train_modt:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda train --config config/config.yaml --method modt --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/dt.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.modt, method_env_params.modt]
    outs:
    - results/models/modt/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  evaluate_modt:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda evaluate --config config/config.yaml --method modt --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/dt.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/modt/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/modt/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  train_morvs_p:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda train --config config/config.yaml --method morvs_p --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/nets.py,
      src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.morvs_p, method_env_params.morvs_p]
    outs:
    - results/models/morvs_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  evaluate_morvs_p:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda evaluate --config config/config.yaml --method morvs_p --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py,
      'results/models/morvs_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/morvs_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  train_morvs:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda train --config config/config.yaml --method morvs --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/nets.py,
      src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.morvs, method_env_params.morvs]
    outs:
    - results/models/morvs/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  evaluate_morvs:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda evaluate --config config/config.yaml --method morvs --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py,
      'results/models/morvs/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/morvs/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  train_bc_p:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda train --config config/config.yaml --method bc_p --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.bc_p, method_env_params.bc_p]
    outs:
    - results/models/bc_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  evaluate_bc_p:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda evaluate --config config/config.yaml --method bc_p --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/bc_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/bc_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  train_bc:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda train --config config/config.yaml --method bc --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.bc, method_env_params.bc]
    outs:
    - results/models/bc/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  evaluate_bc:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda evaluate --config config/config.yaml --method bc --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/bc/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/bc/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  train_cql_p:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda train --config config/config.yaml --method cql_p --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/cql.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.cql_p, method_env_params.cql_p]
    outs:
    - results/models/cql_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  evaluate_cql_p:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda evaluate --config config/config.yaml --method cql_p --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/cql.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/cql_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/cql_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  train_cql:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda train --config config/config.yaml --method cql --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/cql.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.cql, method_env_params.cql]
    outs:
    - results/models/cql/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}: {persist: true}
  evaluate_cql:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
    cmd: peda evaluate --config config/config.yaml --method cql --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/cql.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/cql/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval]
    outs: ['results/eval/cql/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  evaluate_behavior:
    matrix: {env: '${envs}', quality: '${datasets.qualities}', dist: '${datasets.dists}'}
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
  tables:
    cmd: peda tables --config config/config.yaml
    deps: [src/peda/report/tables.py, src/peda/report/following.py, src/peda/report/cli.py, src/peda/anchors.py,
      src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/vocab.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, 'results/eval/modt_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/behavior/MO-Ant-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Ant-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Ant-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Ant-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-Hopper-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Hopper-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-Hopper-v3_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Hopper-v3_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform.npz']
    params:
    - config/config.yaml: [seeds, datasets.n_traj]
    outs: [results/tables]
  plots:
    cmd: peda plots --config config/config.yaml
    deps: [src/peda/report/plots.py, src/peda/report/tables.py, src/peda/report/following.py, src/peda/report/cli.py,
      src/peda/metrics.py, src/peda/results.py, src/peda/vocab.py, 'results/eval/modt_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/modt/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/modt/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/morvs/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/morvs/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/bc/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/bc/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/cql/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/eval/cql/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/eval/behavior/MO-Ant-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Ant-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Ant-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Ant-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-Hopper-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Hopper-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-Hopper-v3_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Hopper-v3_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform.json',
      'results/eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform.npz', 'results/eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform.npz']
    params:
    - config/config.yaml: [seeds, datasets.n_traj]
    outs: [results/plots]
  curves:
    cmd: peda curves --config config/config.yaml
    deps: [src/peda/report/curves.py, src/peda/report/tables.py, src/peda/vocab.py, src/peda/training/export.py,
      'results/models/modt_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform', 'results/models/modt_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform',
      'results/models/modt_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt/MO-Ant-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt/MO-Ant-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt/MO-Hopper-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt/MO-Hopper-v3_${datasets.n_traj}_expert_uniform', 'results/models/modt/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform',
      'results/models/modt/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/modt/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform', 'results/models/modt/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform', 'results/models/morvs_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs/MO-Ant-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs/MO-Ant-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs/MO-Hopper-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs/MO-Hopper-v3_${datasets.n_traj}_expert_uniform', 'results/models/morvs/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/morvs/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform', 'results/models/morvs/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform', 'results/models/bc_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform',
      'results/models/bc_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc/MO-Ant-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc/MO-Ant-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc/MO-Hopper-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc/MO-Hopper-v3_${datasets.n_traj}_expert_uniform', 'results/models/bc/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform',
      'results/models/bc/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/bc/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform', 'results/models/bc/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform', 'results/models/cql_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform',
      'results/models/cql_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql/MO-Ant-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql/MO-Ant-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql/MO-Hopper-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql/MO-Hopper-v3_${datasets.n_traj}_expert_uniform', 'results/models/cql/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform',
      'results/models/cql/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform',
      'results/models/cql/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform', 'results/models/cql/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform']
    params:
    - config/config.yaml: [seeds, datasets.n_traj]
    outs: [results/curves]
metrics: [results/tables/metrics.json]
plots: [results/plots/pareto_MO-Ant-v2_expert_uniform.png, results/plots/return_following_MO-Ant-v2_expert_uniform.png,
  results/plots/pareto_MO-Ant-v2_amateur_uniform.png, results/plots/return_following_MO-Ant-v2_amateur_uniform.png,
  results/plots/pareto_MO-HalfCheetah-v2_expert_uniform.png, results/plots/return_following_MO-HalfCheetah-v2_expert_uniform.png,
  results/plots/pareto_MO-HalfCheetah-v2_amateur_uniform.png, results/plots/return_following_MO-HalfCheetah-v2_amateur_uniform.png,
  results/plots/pareto_MO-Hopper-v2_expert_uniform.png, results/plots/return_following_MO-Hopper-v2_expert_uniform.png,
  results/plots/pareto_MO-Hopper-v2_amateur_uniform.png, results/plots/return_following_MO-Hopper-v2_amateur_uniform.png,
  results/plots/pareto_MO-Hopper-v3_expert_uniform.png, results/plots/return_following_MO-Hopper-v3_expert_uniform.png,
  results/plots/pareto_MO-Hopper-v3_amateur_uniform.png, results/plots/return_following_MO-Hopper-v3_amateur_uniform.png,
  results/plots/pareto_MO-Swimmer-v2_expert_uniform.png, results/plots/return_following_MO-Swimmer-v2_expert_uniform.png,
  results/plots/pareto_MO-Swimmer-v2_amateur_uniform.png, results/plots/return_following_MO-Swimmer-v2_amateur_uniform.png,
  results/plots/pareto_MO-Walker2d-v2_expert_uniform.png, results/plots/return_following_MO-Walker2d-v2_expert_uniform.png,
  results/plots/pareto_MO-Walker2d-v2_amateur_uniform.png, results/plots/return_following_MO-Walker2d-v2_amateur_uniform.png,
  results/dataset_stats/dataset_returns_MO-Ant-v2.png, results/dataset_stats/dataset_returns_MO-HalfCheetah-v2.png,
  results/dataset_stats/dataset_returns_MO-Hopper-v2.png, results/dataset_stats/dataset_returns_MO-Hopper-v3.png,
  results/dataset_stats/dataset_returns_MO-Swimmer-v2.png, results/dataset_stats/dataset_returns_MO-Walker2d-v2.png,
  {hv_share_expert_uniform_modt_p: {template: bar_horizontal, title: 'MODT(P): hypervolume, % of B, High-H-Expert',
      x: MODT(P) mean, y: {results/tables/hv_share_expert_uniform.csv: environment}, x_label: '% of B'}}, {hv_share_expert_uniform_modt: {
      template: bar_horizontal, title: 'MODT: hypervolume, % of B, High-H-Expert', x: MODT mean, y: {results/tables/hv_share_expert_uniform.csv: environment},
      x_label: '% of B'}}, {hv_share_expert_uniform_morvs_p: {template: bar_horizontal, title: 'MORvS(P): hypervolume,
        % of B, High-H-Expert', x: MORvS(P) mean, y: {results/tables/hv_share_expert_uniform.csv: environment},
      x_label: '% of B'}}, {hv_share_expert_uniform_morvs: {template: bar_horizontal, title: 'MORvS: hypervolume,
        % of B, High-H-Expert', x: MORvS mean, y: {results/tables/hv_share_expert_uniform.csv: environment}, x_label: '%
        of B'}}, {hv_share_expert_uniform_bc_p: {template: bar_horizontal, title: 'BC(P): hypervolume, % of B, High-H-Expert',
      x: BC(P) mean, y: {results/tables/hv_share_expert_uniform.csv: environment}, x_label: '% of B'}}, {hv_share_expert_uniform_bc: {
      template: bar_horizontal, title: 'BC: hypervolume, % of B, High-H-Expert', x: BC mean, y: {results/tables/hv_share_expert_uniform.csv: environment},
      x_label: '% of B'}}, {hv_share_expert_uniform_cql_p: {template: bar_horizontal, title: 'CQL(P): hypervolume,
        % of B, High-H-Expert', x: CQL(P) mean, y: {results/tables/hv_share_expert_uniform.csv: environment}, x_label: '%
        of B'}}, {hv_share_expert_uniform_cql: {template: bar_horizontal, title: 'CQL: hypervolume, % of B, High-H-Expert',
      x: CQL mean, y: {results/tables/hv_share_expert_uniform.csv: environment}, x_label: '% of B'}}, {hv_share_amateur_uniform_modt_p: {
      template: bar_horizontal, title: 'MODT(P): hypervolume, % of B, High-H-Amateur', x: MODT(P) mean, y: {results/tables/hv_share_amateur_uniform.csv: environment},
      x_label: '% of B'}}, {hv_share_amateur_uniform_modt: {template: bar_horizontal, title: 'MODT: hypervolume,
        % of B, High-H-Amateur', x: MODT mean, y: {results/tables/hv_share_amateur_uniform.csv: environment}, x_label: '%
        of B'}}, {hv_share_amateur_uniform_morvs_p: {template: bar_horizontal, title: 'MORvS(P): hypervolume, %
        of B, High-H-Amateur', x: MORvS(P) mean, y: {results/tables/hv_share_amateur_uniform.csv: environment},
      x_label: '% of B'}}, {hv_share_amateur_uniform_morvs: {template: bar_horizontal, title: 'MORvS: hypervolume,
        % of B, High-H-Amateur', x: MORvS mean, y: {results/tables/hv_share_amateur_uniform.csv: environment}, x_label: '%
        of B'}}, {hv_share_amateur_uniform_bc_p: {template: bar_horizontal, title: 'BC(P): hypervolume, % of B,
        High-H-Amateur', x: BC(P) mean, y: {results/tables/hv_share_amateur_uniform.csv: environment}, x_label: '%
        of B'}}, {hv_share_amateur_uniform_bc: {template: bar_horizontal, title: 'BC: hypervolume, % of B, High-H-Amateur',
      x: BC mean, y: {results/tables/hv_share_amateur_uniform.csv: environment}, x_label: '% of B'}}, {hv_share_amateur_uniform_cql_p: {
      template: bar_horizontal, title: 'CQL(P): hypervolume, % of B, High-H-Amateur', x: CQL(P) mean, y: {results/tables/hv_share_amateur_uniform.csv: environment},
      x_label: '% of B'}}, {hv_share_amateur_uniform_cql: {template: bar_horizontal, title: 'CQL: hypervolume, %
        of B, High-H-Amateur', x: CQL mean, y: {results/tables/hv_share_amateur_uniform.csv: environment}, x_label: '%
        of B'}}, {results/curves/loss: {x: step, y: loss, x_label: step, y_label: loss}}, {results/curves/lr: {
      x: step, y: lr, x_label: step, y_label: lr}}]
