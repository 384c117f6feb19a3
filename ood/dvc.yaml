# The OOD stages (`dvc repro ood/dvc.yaml`), the jobs of `snakemake ood`: the config's
# `ood:` methods on the shattered / trimmed variants; generated with ../dvc.yaml.
# Each stage runs from the repository root (wdir), as ../dvc.yaml's do.
vars: [../config/config.yaml]
stages:
  ood_fit_rtg:
    matrix: {env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2], quality: [
        expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda fit-rtg --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/rtg.py, src/peda/datasets.py, src/peda/vocab.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_expert_${item.dist}_${item.kind}.h5']
    params:
    - config/config.yaml: [rtg]
    outs: ['results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.json']
  ood_train_dt:
    matrix: {method: [modt_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/dt.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.modt_p, method_env_params.modt_p]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}: {
        persist: true}
  ood_train_rvs:
    matrix: {method: [morvs_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py, src/peda/methods/nets.py,
      src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.morvs_p, method_env_params.morvs_p]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}: {
        persist: true}
  ood_train_bc:
    matrix: {method: [bc_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.bc_p, method_env_params.bc_p]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}: {
        persist: true}
  ood_train_cql:
    matrix: {method: [cql_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda train --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/train.py, src/peda/training/inputs.py, src/peda/training/checkpoint.py, src/peda/training/export.py,
      src/peda/training/seeds.py, src/peda/training/cli.py, src/peda/datasets.py, src/peda/rtg.py, src/peda/envs/__init__.py,
      src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py,
      src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py,
      src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, src/peda/methods/__init__.py,
      src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/cql.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.h5',
      'results/rtg/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}.json']
    params:
    - config/config.yaml: [seeds, train, threads.train, method_params.cql_p, method_env_params.cql_p]
    outs:
    - results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}: {
        persist: true}
  ood_evaluate_dt_complete:
    matrix: {method: [modt_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform]}
    wdir: ..
    cmd: peda ood-evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/dt.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval, ood.eval]
    outs: ['results/ood_eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ood_evaluate_dt:
    matrix: {method: [modt_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda ood-evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/dt.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}']
    params:
    - config/config.yaml: [seeds, eval, ood.eval]
    outs: ['results/ood_eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}']
  ood_evaluate_rvs_complete:
    matrix: {method: [morvs_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform]}
    wdir: ..
    cmd: peda ood-evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval, ood.eval]
    outs: ['results/ood_eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ood_evaluate_rvs:
    matrix: {method: [morvs_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda ood-evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/data.py,
      src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py, src/peda/methods/rvs.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}']
    params:
    - config/config.yaml: [seeds, eval, ood.eval]
    outs: ['results/ood_eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}']
  ood_evaluate_bc_complete:
    matrix: {method: [bc_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform]}
    wdir: ..
    cmd: peda ood-evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval, ood.eval]
    outs: ['results/ood_eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ood_evaluate_bc:
    matrix: {method: [bc_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda ood-evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/bc.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}']
    params:
    - config/config.yaml: [seeds, eval, ood.eval]
    outs: ['results/ood_eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}']
  ood_evaluate_cql_complete:
    matrix: {method: [cql_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform]}
    wdir: ..
    cmd: peda ood-evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/cql.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
    params:
    - config/config.yaml: [seeds, eval, ood.eval]
    outs: ['results/ood_eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}']
  ood_evaluate_cql:
    matrix: {method: [cql_p], env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2],
      quality: [expert, amateur], dist: [uniform], kind: [shattered, trimmed]}
    wdir: ..
    cmd: peda ood-evaluate --config config/config.yaml --method ${item.method} --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/metrics.py, src/peda/preferences.py, src/peda/rtg.py,
      src/peda/envs/__init__.py, src/peda/envs/batched.py, src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py,
      src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py, src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py,
      src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py, src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py,
      src/peda/methods/__init__.py, src/peda/methods/artifact.py, src/peda/methods/base.py, src/peda/methods/cql.py,
      src/peda/methods/data.py, src/peda/methods/nets.py, src/peda/methods/optim.py, src/peda/methods/registry.py,
      'results/models/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}']
    params:
    - config/config.yaml: [seeds, eval, ood.eval]
    outs: ['results/ood_eval/${item.method}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}_${item.kind}']
  ood_evaluate_behavior:
    matrix: {env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2], quality: [
        expert, amateur], dist: [uniform]}
    wdir: ..
    cmd: peda ood-evaluate-behavior --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/evaluate.py, src/peda/results.py, src/peda/behavior/policy.py, src/peda/metrics.py, src/peda/preferences.py,
      src/peda/datasets.py, src/peda/behavior/ensemble.py, src/peda/envs/__init__.py, src/peda/envs/batched.py,
      src/peda/envs/mo_env.py, src/peda/envs/models.py, src/peda/envs/registry.py, src/peda/envs/tasks.py, src/peda/envs/d4morl/__init__.py,
      src/peda/envs/d4morl/ant.py, src/peda/envs/d4morl/halfcheetah.py, src/peda/envs/d4morl/hopper.py, src/peda/envs/d4morl/swimmer.py,
      src/peda/envs/d4morl/walker2d.py, src/peda/vocab.py, '${behavior.dir}/${item.env}/ensemble.json', '${behavior.dir}/${item.env}/policies.npz',
      'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5']
    params:
    - config/config.yaml: [behavior.dir, eval, ood.eval]
    outs: ['results/ood_eval/behavior/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.npz', 'results/ood_eval/behavior/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.json']
  ood_fit_front:
    matrix: {env: [MO-Ant-v2, MO-HalfCheetah-v2, MO-Hopper-v2, MO-Hopper-v3, MO-Swimmer-v2, MO-Walker2d-v2], quality: [
        expert, amateur], dist: [uniform]}
    wdir: ..
    cmd: peda fit-front --config config/config.yaml --dataset ${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}
    deps: [src/peda/front.py, src/peda/datasets.py, src/peda/metrics.py, src/peda/vocab.py, 'data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.h5']
    params:
    - config/config.yaml: [ood.front]
    outs: ['results/front/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}.safetensors']
  ood_report:
    wdir: ..
    cmd: peda ood-report --config config/config.yaml
    deps: [src/peda/ood.py, src/peda/front.py, src/peda/variants.py, src/peda/report/plots.py, src/peda/report/tables.py,
      src/peda/results.py, src/peda/datasets.py, src/peda/vocab.py, 'results/front/MO-Ant-v2_${datasets.n_traj}_expert_uniform.safetensors',
      'results/front/MO-Ant-v2_${datasets.n_traj}_amateur_uniform.safetensors', 'results/front/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.safetensors',
      'results/front/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.safetensors', 'results/front/MO-Hopper-v2_${datasets.n_traj}_expert_uniform.safetensors',
      'results/front/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform.safetensors', 'results/front/MO-Hopper-v3_${datasets.n_traj}_expert_uniform.safetensors',
      'results/front/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform.safetensors', 'results/front/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform.safetensors',
      'results/front/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform.safetensors', 'results/front/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform.safetensors',
      'results/front/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform.safetensors', 'results/ood_eval/modt_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/modt_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/modt_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/modt_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/modt_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/modt_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/modt_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/modt_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/modt_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/modt_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/modt_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/morvs_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/morvs_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/morvs_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/morvs_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/morvs_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/morvs_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/bc_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/bc_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/bc_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/bc_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/bc_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/bc_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/bc_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/bc_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/bc_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/bc_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/cql_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/cql_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/cql_p/MO-Ant-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/cql_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/cql_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/cql_p/MO-Ant-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/cql_p/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/cql_p/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/cql_p/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/cql_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform',
      'results/ood_eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_shattered', 'results/ood_eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform_trimmed',
      'results/ood_eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform', 'results/ood_eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_shattered',
      'results/ood_eval/cql_p/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform_trimmed', 'results/ood_eval/behavior/MO-Ant-v2_${datasets.n_traj}_expert_uniform.json',
      'results/ood_eval/behavior/MO-Ant-v2_${datasets.n_traj}_expert_uniform.npz', 'results/ood_eval/behavior/MO-Ant-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/ood_eval/behavior/MO-Ant-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/ood_eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.json',
      'results/ood_eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_expert_uniform.npz', 'results/ood_eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/ood_eval/behavior/MO-HalfCheetah-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/ood_eval/behavior/MO-Hopper-v2_${datasets.n_traj}_expert_uniform.json',
      'results/ood_eval/behavior/MO-Hopper-v2_${datasets.n_traj}_expert_uniform.npz', 'results/ood_eval/behavior/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/ood_eval/behavior/MO-Hopper-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/ood_eval/behavior/MO-Hopper-v3_${datasets.n_traj}_expert_uniform.json',
      'results/ood_eval/behavior/MO-Hopper-v3_${datasets.n_traj}_expert_uniform.npz', 'results/ood_eval/behavior/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform.json',
      'results/ood_eval/behavior/MO-Hopper-v3_${datasets.n_traj}_amateur_uniform.npz', 'results/ood_eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform.json',
      'results/ood_eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_expert_uniform.npz', 'results/ood_eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/ood_eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform.npz', 'results/ood_eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform.json',
      'results/ood_eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_expert_uniform.npz', 'results/ood_eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform.json',
      'results/ood_eval/behavior/MO-Walker2d-v2_${datasets.n_traj}_amateur_uniform.npz', 'data/d4morl/MO-Ant-v2/MO-Ant-v2_${datasets.n_traj}_expert_uniform_shattered.h5',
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
    - config/config.yaml: [seeds, datasets.n_traj, ood]
    outs: [results/ood]
