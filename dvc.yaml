# Generated from config/config.yaml by `peda dvc-yaml --config config/config.yaml --out dvc.yaml`;
# do not edit: change the config or src/peda/workflow.py and regenerate
# (tests/test_workflow.py fails when this file is stale).
stages:
  dvc_yaml:
    cmd: peda dvc-yaml --check --config config/config.yaml --out dvc.yaml --stamp results/.dvc_yaml_fresh
    deps:
    - config/config.yaml
    - workflow/rules/methods
    - src/peda/workflow.py
    outs:
    - results/.dvc_yaml_fresh:
        cache: false
        persist: true
  collect:
    foreach:
      MO-Ant-v2_200_expert_uniform:
        env: MO-Ant-v2
        path: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        args: --env MO-Ant-v2 --quality expert --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --no-progress
      MO-Ant-v2_200_amateur_uniform:
        env: MO-Ant-v2
        path: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        args: --env MO-Ant-v2 --quality amateur --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform:
        env: MO-HalfCheetah-v2
        path: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        args: --env MO-HalfCheetah-v2 --quality expert --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform:
        env: MO-HalfCheetah-v2
        path: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        args: --env MO-HalfCheetah-v2 --quality amateur --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --no-progress
      MO-Hopper-v2_200_expert_uniform:
        env: MO-Hopper-v2
        path: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        args: --env MO-Hopper-v2 --quality expert --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --no-progress
      MO-Hopper-v2_200_amateur_uniform:
        env: MO-Hopper-v2
        path: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        args: --env MO-Hopper-v2 --quality amateur --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --no-progress
      MO-Hopper-v3_200_expert_uniform:
        env: MO-Hopper-v3
        path: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        args: --env MO-Hopper-v3 --quality expert --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --no-progress
      MO-Hopper-v3_200_amateur_uniform:
        env: MO-Hopper-v3
        path: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        args: --env MO-Hopper-v3 --quality amateur --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --no-progress
      MO-Swimmer-v2_200_expert_uniform:
        env: MO-Swimmer-v2
        path: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        args: --env MO-Swimmer-v2 --quality expert --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --no-progress
      MO-Swimmer-v2_200_amateur_uniform:
        env: MO-Swimmer-v2
        path: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        args: --env MO-Swimmer-v2 --quality amateur --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --no-progress
      MO-Walker2d-v2_200_expert_uniform:
        env: MO-Walker2d-v2
        path: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        args: --env MO-Walker2d-v2 --quality expert --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --no-progress
      MO-Walker2d-v2_200_amateur_uniform:
        env: MO-Walker2d-v2
        path: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        args: --env MO-Walker2d-v2 --quality amateur --dist uniform --n-traj 200 --seed 0 --batch-size 64 --behavior-dir data/behavior --out data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --no-progress
    do:
      cmd: peda collect ${item.args}
      deps:
      - results/.dvc_yaml_fresh
      - src/peda/collect.py
      - src/peda/datasets.py
      - src/peda/preferences.py
      - src/peda/behavior/ensemble.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - data/behavior/${item.env}/ensemble.json
      - data/behavior/${item.env}/policies.npz
      params:
      - config/config.yaml:
        - behavior.dir
        - datasets.seed
        - datasets.batch_size
      outs:
      - ${item.path}
  variant:
    foreach:
      MO-Ant-v2_200_expert_uniform_shattered:
        src: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        path: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --out data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform_shattered.h5
      MO-Ant-v2_200_expert_uniform_narrow:
        src: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        path: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --out data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform_narrow.h5
      MO-Ant-v2_200_amateur_uniform_shattered:
        src: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --out data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform_shattered.h5
      MO-Ant-v2_200_amateur_uniform_narrow:
        src: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --out data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform_narrow.h5
      MO-HalfCheetah-v2_200_expert_uniform_shattered:
        src: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        path: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --out data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform_shattered.h5
      MO-HalfCheetah-v2_200_expert_uniform_narrow:
        src: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        path: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --out data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform_narrow.h5
      MO-HalfCheetah-v2_200_amateur_uniform_shattered:
        src: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --out data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform_shattered.h5
      MO-HalfCheetah-v2_200_amateur_uniform_narrow:
        src: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --out data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform_narrow.h5
      MO-Hopper-v2_200_expert_uniform_shattered:
        src: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        path: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --out data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform_shattered.h5
      MO-Hopper-v2_200_expert_uniform_narrow:
        src: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        path: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --out data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform_narrow.h5
      MO-Hopper-v2_200_amateur_uniform_shattered:
        src: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --out data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform_shattered.h5
      MO-Hopper-v2_200_amateur_uniform_narrow:
        src: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --out data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform_narrow.h5
      MO-Hopper-v3_200_expert_uniform_shattered:
        src: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        path: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --out data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform_shattered.h5
      MO-Hopper-v3_200_expert_uniform_narrow:
        src: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        path: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --out data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform_narrow.h5
      MO-Hopper-v3_200_amateur_uniform_shattered:
        src: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        path: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --out data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform_shattered.h5
      MO-Hopper-v3_200_amateur_uniform_narrow:
        src: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        path: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --out data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform_narrow.h5
      MO-Swimmer-v2_200_expert_uniform_shattered:
        src: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        path: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --out data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform_shattered.h5
      MO-Swimmer-v2_200_expert_uniform_narrow:
        src: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        path: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --out data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform_narrow.h5
      MO-Swimmer-v2_200_amateur_uniform_shattered:
        src: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --out data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform_shattered.h5
      MO-Swimmer-v2_200_amateur_uniform_narrow:
        src: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --out data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform_narrow.h5
      MO-Walker2d-v2_200_expert_uniform_shattered:
        src: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        path: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --out data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform_shattered.h5
      MO-Walker2d-v2_200_expert_uniform_narrow:
        src: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        path: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --out data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform_narrow.h5
      MO-Walker2d-v2_200_amateur_uniform_shattered:
        src: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform_shattered.h5
        args: --kind shattered --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --out data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform_shattered.h5
      MO-Walker2d-v2_200_amateur_uniform_narrow:
        src: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        path: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform_narrow.h5
        args: --kind narrow --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --out data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform_narrow.h5
    do:
      cmd: peda variant ${item.args}
      deps:
      - src/peda/variants.py
      - src/peda/datasets.py
      - ${item.src}
      outs:
      - ${item.path}
  dataset_stats:
    cmd: peda dataset-stats --datasets data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform_shattered.h5 data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform_narrow.h5 data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform_shattered.h5 data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform_narrow.h5 data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform_shattered.h5 data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform_narrow.h5 data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform_shattered.h5 data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform_narrow.h5 data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform_shattered.h5 data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform_narrow.h5 data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform_shattered.h5 data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform_narrow.h5 data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform_shattered.h5 data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform_narrow.h5 data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform_shattered.h5 data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform_narrow.h5 data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform_shattered.h5 data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform_narrow.h5 data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform_shattered.h5 data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform_narrow.h5 data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform_shattered.h5 data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform_narrow.h5 data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform_shattered.h5 data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform_narrow.h5 --out-dir results/dataset_stats --plots-dir results/dataset_stats
    deps:
    - src/peda/report/dataset_stats.py
    - src/peda/datasets.py
    - src/peda/envs/tasks.py
    - data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
    - data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
    - data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
    - data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
    - data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
    - data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
    - data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
    - data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
    - data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
    - data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
    - data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
    - data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
    - data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform_shattered.h5
    - data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform_narrow.h5
    - data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform_shattered.h5
    - data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform_narrow.h5
    - data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform_shattered.h5
    - data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform_narrow.h5
    - data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform_shattered.h5
    - data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform_narrow.h5
    - data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform_shattered.h5
    - data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform_narrow.h5
    - data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform_shattered.h5
    - data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform_narrow.h5
    - data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform_shattered.h5
    - data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform_narrow.h5
    - data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform_shattered.h5
    - data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform_narrow.h5
    - data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform_shattered.h5
    - data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform_narrow.h5
    - data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform_shattered.h5
    - data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform_narrow.h5
    - data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform_shattered.h5
    - data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform_narrow.h5
    - data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform_shattered.h5
    - data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform_narrow.h5
    outs:
    - results/dataset_stats
  fit_rtg:
    foreach:
      MO-Ant-v2_200_expert_uniform:
        src: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        path: results/rtg/MO-Ant-v2_200_expert_uniform.json
        args: --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --out results/rtg/MO-Ant-v2_200_expert_uniform.json
      MO-Ant-v2_200_amateur_uniform:
        src: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        path: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        args: --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --out results/rtg/MO-Ant-v2_200_amateur_uniform.json
      MO-HalfCheetah-v2_200_expert_uniform:
        src: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        path: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        args: --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --out results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
      MO-HalfCheetah-v2_200_amateur_uniform:
        src: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        path: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        args: --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --out results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
      MO-Hopper-v2_200_expert_uniform:
        src: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        path: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        args: --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --out results/rtg/MO-Hopper-v2_200_expert_uniform.json
      MO-Hopper-v2_200_amateur_uniform:
        src: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        path: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        args: --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --out results/rtg/MO-Hopper-v2_200_amateur_uniform.json
      MO-Hopper-v3_200_expert_uniform:
        src: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        path: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        args: --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --out results/rtg/MO-Hopper-v3_200_expert_uniform.json
      MO-Hopper-v3_200_amateur_uniform:
        src: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        path: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        args: --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --out results/rtg/MO-Hopper-v3_200_amateur_uniform.json
      MO-Swimmer-v2_200_expert_uniform:
        src: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        path: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        args: --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --out results/rtg/MO-Swimmer-v2_200_expert_uniform.json
      MO-Swimmer-v2_200_amateur_uniform:
        src: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        path: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        args: --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --out results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
      MO-Walker2d-v2_200_expert_uniform:
        src: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        path: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        args: --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --out results/rtg/MO-Walker2d-v2_200_expert_uniform.json
      MO-Walker2d-v2_200_amateur_uniform:
        src: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        path: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        args: --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --out results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
    do:
      cmd: peda fit-rtg ${item.args}
      deps:
      - src/peda/rtg.py
      - src/peda/datasets.py
      - ${item.src}
      params:
      - config/config.yaml:
        - rtg
      outs:
      - ${item.path}
  train_modt_p:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 0 --out results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 1 --out results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 2 --out results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 0 --out results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 1 --out results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 2 --out results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 0 --out results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 1 --out results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 2 --out results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 0 --out results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 1 --out results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 2 --out results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 0 --out results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 1 --out results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 2 --out results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 0 --out results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 1 --out results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 2 --out results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 0 --out results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 1 --out results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 2 --out results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 0 --out results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 1 --out results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 2 --out results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 0 --out results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 1 --out results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 2 --out results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 0 --out results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 1 --out results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 2 --out results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 0 --out results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 1 --out results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 2 --out results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --method modt_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 0 --out results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --method modt_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 1 --out results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --method modt_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 2 --out results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
    do:
      cmd: peda train ${item.args}
      deps:
      - src/peda/train.py
      - src/peda/datasets.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/dt.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dataset}
      - ${item.rtg}
      params:
      - config/config.yaml:
        - train
        - method_params.default
        - method_params.modt_p
      outs:
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      plots:
      - ${item.dir}/train_log.csv
  evaluate_modt_p:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dir: results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed0
        out: results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed0
        args: --policy results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed0 --out results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dir: results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed1
        out: results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed1
        args: --policy results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed1 --out results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dir: results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed2
        out: results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed2
        args: --policy results/models/modt_p/MO-Ant-v2_200_expert_uniform/seed2 --out results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dir: results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed0
        out: results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed0 --out results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dir: results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed1
        out: results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed1 --out results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dir: results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed2
        out: results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt_p/MO-Ant-v2_200_amateur_uniform/seed2 --out results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        out: results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --policy results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0 --out results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        out: results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --policy results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1 --out results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        out: results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --policy results/models/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2 --out results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        out: results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --out results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        out: results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --out results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dir: results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        out: results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --out results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dir: results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed0
        out: results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed0
        args: --policy results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed0 --out results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dir: results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed1
        out: results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed1
        args: --policy results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed1 --out results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dir: results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed2
        out: results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed2
        args: --policy results/models/modt_p/MO-Hopper-v2_200_expert_uniform/seed2 --out results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dir: results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0
        out: results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0 --out results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dir: results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1
        out: results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1 --out results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dir: results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2
        out: results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2 --out results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dir: results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed0
        out: results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed0
        args: --policy results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed0 --out results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dir: results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed1
        out: results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed1
        args: --policy results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed1 --out results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dir: results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed2
        out: results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed2
        args: --policy results/models/modt_p/MO-Hopper-v3_200_expert_uniform/seed2 --out results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dir: results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0
        out: results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --policy results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0 --out results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dir: results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1
        out: results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --policy results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1 --out results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dir: results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2
        out: results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --policy results/models/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2 --out results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dir: results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0
        out: results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --policy results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0 --out results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dir: results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1
        out: results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --policy results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1 --out results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dir: results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2
        out: results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --policy results/models/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2 --out results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dir: results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        out: results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0 --out results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dir: results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        out: results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1 --out results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dir: results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        out: results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2 --out results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dir: results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0
        out: results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --policy results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0 --out results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dir: results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1
        out: results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --policy results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1 --out results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dir: results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2
        out: results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --policy results/models/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2 --out results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dir: results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        out: results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0 --out results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dir: results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        out: results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1 --out results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dir: results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        out: results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2 --out results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/dt.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      params:
      - config/config.yaml:
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  train_modt:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Ant-v2_200_expert_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 0 --out results/models/modt/MO-Ant-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Ant-v2_200_expert_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 1 --out results/models/modt/MO-Ant-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Ant-v2_200_expert_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 2 --out results/models/modt/MO-Ant-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Ant-v2_200_amateur_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 0 --out results/models/modt/MO-Ant-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Ant-v2_200_amateur_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 1 --out results/models/modt/MO-Ant-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Ant-v2_200_amateur_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 2 --out results/models/modt/MO-Ant-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 0 --out results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 1 --out results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 2 --out results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 0 --out results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 1 --out results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 2 --out results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Hopper-v2_200_expert_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 0 --out results/models/modt/MO-Hopper-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Hopper-v2_200_expert_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 1 --out results/models/modt/MO-Hopper-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Hopper-v2_200_expert_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 2 --out results/models/modt/MO-Hopper-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 0 --out results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 1 --out results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 2 --out results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/modt/MO-Hopper-v3_200_expert_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 0 --out results/models/modt/MO-Hopper-v3_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/modt/MO-Hopper-v3_200_expert_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 1 --out results/models/modt/MO-Hopper-v3_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/modt/MO-Hopper-v3_200_expert_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 2 --out results/models/modt/MO-Hopper-v3_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 0 --out results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 1 --out results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 2 --out results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 0 --out results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 1 --out results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 2 --out results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 0 --out results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 1 --out results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 2 --out results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 0 --out results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 1 --out results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 2 --out results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --method modt --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 0 --out results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed0 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --method modt --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 1 --out results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed1 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --method modt --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 2 --out results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed2 --profile default --set steps=200 --device cpu --threads 1 --no-resume --no-progress
    do:
      cmd: peda train ${item.args}
      deps:
      - src/peda/train.py
      - src/peda/datasets.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/dt.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dataset}
      - ${item.rtg}
      params:
      - config/config.yaml:
        - train
        - method_params.default
        - method_params.modt
      outs:
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      plots:
      - ${item.dir}/train_log.csv
  evaluate_modt:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dir: results/models/modt/MO-Ant-v2_200_expert_uniform/seed0
        out: results/eval/modt/MO-Ant-v2_200_expert_uniform/seed0
        args: --policy results/models/modt/MO-Ant-v2_200_expert_uniform/seed0 --out results/eval/modt/MO-Ant-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dir: results/models/modt/MO-Ant-v2_200_expert_uniform/seed1
        out: results/eval/modt/MO-Ant-v2_200_expert_uniform/seed1
        args: --policy results/models/modt/MO-Ant-v2_200_expert_uniform/seed1 --out results/eval/modt/MO-Ant-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dir: results/models/modt/MO-Ant-v2_200_expert_uniform/seed2
        out: results/eval/modt/MO-Ant-v2_200_expert_uniform/seed2
        args: --policy results/models/modt/MO-Ant-v2_200_expert_uniform/seed2 --out results/eval/modt/MO-Ant-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dir: results/models/modt/MO-Ant-v2_200_amateur_uniform/seed0
        out: results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt/MO-Ant-v2_200_amateur_uniform/seed0 --out results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dir: results/models/modt/MO-Ant-v2_200_amateur_uniform/seed1
        out: results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt/MO-Ant-v2_200_amateur_uniform/seed1 --out results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dir: results/models/modt/MO-Ant-v2_200_amateur_uniform/seed2
        out: results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt/MO-Ant-v2_200_amateur_uniform/seed2 --out results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dir: results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0
        out: results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --policy results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0 --out results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dir: results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1
        out: results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --policy results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1 --out results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dir: results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2
        out: results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --policy results/models/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2 --out results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dir: results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        out: results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --out results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dir: results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        out: results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --out results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dir: results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        out: results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --out results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dir: results/models/modt/MO-Hopper-v2_200_expert_uniform/seed0
        out: results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed0
        args: --policy results/models/modt/MO-Hopper-v2_200_expert_uniform/seed0 --out results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dir: results/models/modt/MO-Hopper-v2_200_expert_uniform/seed1
        out: results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed1
        args: --policy results/models/modt/MO-Hopper-v2_200_expert_uniform/seed1 --out results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dir: results/models/modt/MO-Hopper-v2_200_expert_uniform/seed2
        out: results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed2
        args: --policy results/models/modt/MO-Hopper-v2_200_expert_uniform/seed2 --out results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dir: results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed0
        out: results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed0 --out results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dir: results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed1
        out: results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed1 --out results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dir: results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed2
        out: results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt/MO-Hopper-v2_200_amateur_uniform/seed2 --out results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dir: results/models/modt/MO-Hopper-v3_200_expert_uniform/seed0
        out: results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed0
        args: --policy results/models/modt/MO-Hopper-v3_200_expert_uniform/seed0 --out results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dir: results/models/modt/MO-Hopper-v3_200_expert_uniform/seed1
        out: results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed1
        args: --policy results/models/modt/MO-Hopper-v3_200_expert_uniform/seed1 --out results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dir: results/models/modt/MO-Hopper-v3_200_expert_uniform/seed2
        out: results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed2
        args: --policy results/models/modt/MO-Hopper-v3_200_expert_uniform/seed2 --out results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dir: results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed0
        out: results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --policy results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed0 --out results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dir: results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed1
        out: results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --policy results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed1 --out results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dir: results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed2
        out: results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --policy results/models/modt/MO-Hopper-v3_200_amateur_uniform/seed2 --out results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dir: results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed0
        out: results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --policy results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed0 --out results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dir: results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed1
        out: results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --policy results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed1 --out results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dir: results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed2
        out: results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --policy results/models/modt/MO-Swimmer-v2_200_expert_uniform/seed2 --out results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dir: results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed0
        out: results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed0 --out results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dir: results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed1
        out: results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed1 --out results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dir: results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed2
        out: results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt/MO-Swimmer-v2_200_amateur_uniform/seed2 --out results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dir: results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed0
        out: results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --policy results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed0 --out results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dir: results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed1
        out: results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --policy results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed1 --out results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dir: results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed2
        out: results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --policy results/models/modt/MO-Walker2d-v2_200_expert_uniform/seed2 --out results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dir: results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed0
        out: results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --policy results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed0 --out results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dir: results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed1
        out: results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --policy results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed1 --out results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dir: results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed2
        out: results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --policy results/models/modt/MO-Walker2d-v2_200_amateur_uniform/seed2 --out results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/dt.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      params:
      - config/config.yaml:
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  train_morvs_p:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 0 --out results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 1 --out results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 2 --out results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 0 --out results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 1 --out results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 2 --out results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 0 --out results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 1 --out results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 2 --out results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 0 --out results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 1 --out results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 2 --out results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 0 --out results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 1 --out results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 2 --out results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 0 --out results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 1 --out results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 2 --out results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 0 --out results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 1 --out results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 2 --out results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --method morvs_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --method morvs_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --method morvs_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
    do:
      cmd: peda train ${item.args}
      deps:
      - src/peda/train.py
      - src/peda/datasets.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/rvs.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dataset}
      - ${item.rtg}
      params:
      - config/config.yaml:
        - train
        - method_params.default
        - method_params.morvs_p
      outs:
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      plots:
      - ${item.dir}/train_log.csv
  evaluate_morvs_p:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dir: results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed0
        out: results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed0 --out results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dir: results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed1
        out: results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed1 --out results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dir: results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed2
        out: results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs_p/MO-Ant-v2_200_expert_uniform/seed2 --out results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0
        out: results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0 --out results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1
        out: results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1 --out results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2
        out: results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2 --out results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        out: results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0 --out results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        out: results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1 --out results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        out: results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2 --out results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        out: results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --out results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        out: results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --out results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        out: results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --out results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dir: results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0
        out: results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0 --out results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dir: results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1
        out: results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1 --out results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dir: results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2
        out: results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2 --out results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0
        out: results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0 --out results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1
        out: results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1 --out results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2
        out: results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2 --out results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dir: results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0
        out: results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0
        args: --policy results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0 --out results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dir: results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1
        out: results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1
        args: --policy results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1 --out results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dir: results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2
        out: results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2
        args: --policy results/models/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2 --out results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dir: results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0
        out: results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --policy results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0 --out results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dir: results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1
        out: results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --policy results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1 --out results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dir: results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2
        out: results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --policy results/models/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2 --out results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dir: results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0
        out: results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0 --out results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dir: results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1
        out: results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1 --out results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dir: results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2
        out: results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2 --out results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        out: results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0 --out results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        out: results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1 --out results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        out: results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2 --out results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dir: results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0
        out: results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0 --out results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dir: results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1
        out: results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1 --out results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dir: results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2
        out: results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2 --out results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        out: results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0 --out results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        out: results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1 --out results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        out: results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2 --out results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/rvs.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      params:
      - config/config.yaml:
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  train_morvs:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Ant-v2_200_expert_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 0 --out results/models/morvs/MO-Ant-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Ant-v2_200_expert_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 1 --out results/models/morvs/MO-Ant-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Ant-v2_200_expert_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 2 --out results/models/morvs/MO-Ant-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 0 --out results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 1 --out results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 2 --out results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 0 --out results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 1 --out results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 2 --out results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 0 --out results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 1 --out results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 2 --out results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 0 --out results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 1 --out results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 2 --out results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 0 --out results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 1 --out results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 2 --out results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 0 --out results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 1 --out results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 2 --out results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --method morvs --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 0 --out results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --method morvs --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 1 --out results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --method morvs --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 2 --out results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
    do:
      cmd: peda train ${item.args}
      deps:
      - src/peda/train.py
      - src/peda/datasets.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/rvs.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dataset}
      - ${item.rtg}
      params:
      - config/config.yaml:
        - train
        - method_params.default
        - method_params.morvs
      outs:
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      plots:
      - ${item.dir}/train_log.csv
  evaluate_morvs:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dir: results/models/morvs/MO-Ant-v2_200_expert_uniform/seed0
        out: results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs/MO-Ant-v2_200_expert_uniform/seed0 --out results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dir: results/models/morvs/MO-Ant-v2_200_expert_uniform/seed1
        out: results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs/MO-Ant-v2_200_expert_uniform/seed1 --out results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dir: results/models/morvs/MO-Ant-v2_200_expert_uniform/seed2
        out: results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs/MO-Ant-v2_200_expert_uniform/seed2 --out results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed0
        out: results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed0 --out results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed1
        out: results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed1 --out results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed2
        out: results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs/MO-Ant-v2_200_amateur_uniform/seed2 --out results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dir: results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0
        out: results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0 --out results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dir: results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1
        out: results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1 --out results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dir: results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2
        out: results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2 --out results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        out: results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --out results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        out: results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --out results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        out: results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --out results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dir: results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed0
        out: results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed0 --out results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dir: results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed1
        out: results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed1 --out results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dir: results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed2
        out: results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs/MO-Hopper-v2_200_expert_uniform/seed2 --out results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed0
        out: results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed0 --out results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed1
        out: results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed1 --out results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed2
        out: results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs/MO-Hopper-v2_200_amateur_uniform/seed2 --out results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dir: results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed0
        out: results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed0
        args: --policy results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed0 --out results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dir: results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed1
        out: results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed1
        args: --policy results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed1 --out results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dir: results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed2
        out: results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed2
        args: --policy results/models/morvs/MO-Hopper-v3_200_expert_uniform/seed2 --out results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dir: results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed0
        out: results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --policy results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed0 --out results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dir: results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed1
        out: results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --policy results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed1 --out results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dir: results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed2
        out: results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --policy results/models/morvs/MO-Hopper-v3_200_amateur_uniform/seed2 --out results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dir: results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed0
        out: results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed0 --out results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dir: results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed1
        out: results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed1 --out results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dir: results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed2
        out: results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs/MO-Swimmer-v2_200_expert_uniform/seed2 --out results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0
        out: results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0 --out results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1
        out: results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1 --out results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2
        out: results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2 --out results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dir: results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed0
        out: results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --policy results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed0 --out results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dir: results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed1
        out: results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --policy results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed1 --out results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dir: results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed2
        out: results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --policy results/models/morvs/MO-Walker2d-v2_200_expert_uniform/seed2 --out results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dir: results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0
        out: results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --policy results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0 --out results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dir: results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1
        out: results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --policy results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1 --out results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dir: results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2
        out: results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --policy results/models/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2 --out results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/rvs.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      params:
      - config/config.yaml:
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  train_bc_p:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 0 --out results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 1 --out results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 2 --out results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 0 --out results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 1 --out results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 2 --out results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 0 --out results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 1 --out results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 2 --out results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 0 --out results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 1 --out results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 2 --out results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 0 --out results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 1 --out results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 2 --out results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 0 --out results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 1 --out results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 2 --out results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 0 --out results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 1 --out results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 2 --out results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 0 --out results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 1 --out results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 2 --out results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 0 --out results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 1 --out results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 2 --out results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 0 --out results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 1 --out results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 2 --out results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 0 --out results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 1 --out results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 2 --out results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --method bc_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 0 --out results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --method bc_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 1 --out results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --method bc_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 2 --out results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
    do:
      cmd: peda train ${item.args}
      deps:
      - src/peda/train.py
      - src/peda/datasets.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/bc.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dataset}
      - ${item.rtg}
      params:
      - config/config.yaml:
        - train
        - method_params.default
        - method_params.bc_p
      outs:
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      plots:
      - ${item.dir}/train_log.csv
  evaluate_bc_p:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dir: results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed0
        out: results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed0
        args: --policy results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed0 --out results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dir: results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed1
        out: results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed1
        args: --policy results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed1 --out results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dir: results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed2
        out: results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed2
        args: --policy results/models/bc_p/MO-Ant-v2_200_expert_uniform/seed2 --out results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dir: results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed0
        out: results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed0 --out results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dir: results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed1
        out: results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed1 --out results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dir: results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed2
        out: results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc_p/MO-Ant-v2_200_amateur_uniform/seed2 --out results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        out: results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --policy results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0 --out results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        out: results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --policy results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1 --out results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        out: results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --policy results/models/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2 --out results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        out: results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --out results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        out: results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --out results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dir: results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        out: results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --out results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dir: results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed0
        out: results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed0
        args: --policy results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed0 --out results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dir: results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed1
        out: results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed1
        args: --policy results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed1 --out results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dir: results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed2
        out: results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed2
        args: --policy results/models/bc_p/MO-Hopper-v2_200_expert_uniform/seed2 --out results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dir: results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0
        out: results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0 --out results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dir: results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1
        out: results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1 --out results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dir: results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2
        out: results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2 --out results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dir: results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed0
        out: results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed0
        args: --policy results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed0 --out results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dir: results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed1
        out: results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed1
        args: --policy results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed1 --out results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dir: results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed2
        out: results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed2
        args: --policy results/models/bc_p/MO-Hopper-v3_200_expert_uniform/seed2 --out results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dir: results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0
        out: results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --policy results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0 --out results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dir: results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1
        out: results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --policy results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1 --out results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dir: results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2
        out: results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --policy results/models/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2 --out results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dir: results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0
        out: results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --policy results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0 --out results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dir: results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1
        out: results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --policy results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1 --out results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dir: results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2
        out: results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --policy results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2 --out results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dir: results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        out: results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0 --out results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dir: results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        out: results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1 --out results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dir: results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        out: results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2 --out results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dir: results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0
        out: results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --policy results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0 --out results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dir: results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1
        out: results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --policy results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1 --out results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dir: results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2
        out: results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --policy results/models/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2 --out results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dir: results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        out: results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0 --out results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dir: results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        out: results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1 --out results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dir: results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        out: results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2 --out results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/bc.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      params:
      - config/config.yaml:
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  train_bc:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Ant-v2_200_expert_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 0 --out results/models/bc/MO-Ant-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Ant-v2_200_expert_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 1 --out results/models/bc/MO-Ant-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Ant-v2_200_expert_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 2 --out results/models/bc/MO-Ant-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Ant-v2_200_amateur_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 0 --out results/models/bc/MO-Ant-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Ant-v2_200_amateur_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 1 --out results/models/bc/MO-Ant-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Ant-v2_200_amateur_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 2 --out results/models/bc/MO-Ant-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 0 --out results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 1 --out results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 2 --out results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 0 --out results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 1 --out results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 2 --out results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Hopper-v2_200_expert_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 0 --out results/models/bc/MO-Hopper-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Hopper-v2_200_expert_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 1 --out results/models/bc/MO-Hopper-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Hopper-v2_200_expert_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 2 --out results/models/bc/MO-Hopper-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 0 --out results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 1 --out results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 2 --out results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/bc/MO-Hopper-v3_200_expert_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 0 --out results/models/bc/MO-Hopper-v3_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/bc/MO-Hopper-v3_200_expert_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 1 --out results/models/bc/MO-Hopper-v3_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/bc/MO-Hopper-v3_200_expert_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 2 --out results/models/bc/MO-Hopper-v3_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 0 --out results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 1 --out results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 2 --out results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 0 --out results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 1 --out results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 2 --out results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 0 --out results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 1 --out results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 2 --out results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 0 --out results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 1 --out results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 2 --out results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --method bc --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 0 --out results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed0 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --method bc --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 1 --out results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed1 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --method bc --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 2 --out results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed2 --profile default --set steps=1000 --device cpu --threads 1 --no-resume --no-progress
    do:
      cmd: peda train ${item.args}
      deps:
      - src/peda/train.py
      - src/peda/datasets.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/bc.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dataset}
      - ${item.rtg}
      params:
      - config/config.yaml:
        - train
        - method_params.default
        - method_params.bc
      outs:
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      plots:
      - ${item.dir}/train_log.csv
  evaluate_bc:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dir: results/models/bc/MO-Ant-v2_200_expert_uniform/seed0
        out: results/eval/bc/MO-Ant-v2_200_expert_uniform/seed0
        args: --policy results/models/bc/MO-Ant-v2_200_expert_uniform/seed0 --out results/eval/bc/MO-Ant-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dir: results/models/bc/MO-Ant-v2_200_expert_uniform/seed1
        out: results/eval/bc/MO-Ant-v2_200_expert_uniform/seed1
        args: --policy results/models/bc/MO-Ant-v2_200_expert_uniform/seed1 --out results/eval/bc/MO-Ant-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dir: results/models/bc/MO-Ant-v2_200_expert_uniform/seed2
        out: results/eval/bc/MO-Ant-v2_200_expert_uniform/seed2
        args: --policy results/models/bc/MO-Ant-v2_200_expert_uniform/seed2 --out results/eval/bc/MO-Ant-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dir: results/models/bc/MO-Ant-v2_200_amateur_uniform/seed0
        out: results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc/MO-Ant-v2_200_amateur_uniform/seed0 --out results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dir: results/models/bc/MO-Ant-v2_200_amateur_uniform/seed1
        out: results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc/MO-Ant-v2_200_amateur_uniform/seed1 --out results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dir: results/models/bc/MO-Ant-v2_200_amateur_uniform/seed2
        out: results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc/MO-Ant-v2_200_amateur_uniform/seed2 --out results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dir: results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0
        out: results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --policy results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0 --out results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dir: results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1
        out: results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --policy results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1 --out results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dir: results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2
        out: results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --policy results/models/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2 --out results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dir: results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        out: results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --out results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dir: results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        out: results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --out results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dir: results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        out: results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --out results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dir: results/models/bc/MO-Hopper-v2_200_expert_uniform/seed0
        out: results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed0
        args: --policy results/models/bc/MO-Hopper-v2_200_expert_uniform/seed0 --out results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dir: results/models/bc/MO-Hopper-v2_200_expert_uniform/seed1
        out: results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed1
        args: --policy results/models/bc/MO-Hopper-v2_200_expert_uniform/seed1 --out results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dir: results/models/bc/MO-Hopper-v2_200_expert_uniform/seed2
        out: results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed2
        args: --policy results/models/bc/MO-Hopper-v2_200_expert_uniform/seed2 --out results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dir: results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed0
        out: results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed0 --out results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dir: results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed1
        out: results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed1 --out results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dir: results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed2
        out: results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc/MO-Hopper-v2_200_amateur_uniform/seed2 --out results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dir: results/models/bc/MO-Hopper-v3_200_expert_uniform/seed0
        out: results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed0
        args: --policy results/models/bc/MO-Hopper-v3_200_expert_uniform/seed0 --out results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dir: results/models/bc/MO-Hopper-v3_200_expert_uniform/seed1
        out: results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed1
        args: --policy results/models/bc/MO-Hopper-v3_200_expert_uniform/seed1 --out results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dir: results/models/bc/MO-Hopper-v3_200_expert_uniform/seed2
        out: results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed2
        args: --policy results/models/bc/MO-Hopper-v3_200_expert_uniform/seed2 --out results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dir: results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed0
        out: results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --policy results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed0 --out results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dir: results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed1
        out: results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --policy results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed1 --out results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dir: results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed2
        out: results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --policy results/models/bc/MO-Hopper-v3_200_amateur_uniform/seed2 --out results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dir: results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed0
        out: results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --policy results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed0 --out results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dir: results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed1
        out: results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --policy results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed1 --out results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dir: results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed2
        out: results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --policy results/models/bc/MO-Swimmer-v2_200_expert_uniform/seed2 --out results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dir: results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed0
        out: results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed0 --out results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dir: results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed1
        out: results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed1 --out results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dir: results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed2
        out: results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc/MO-Swimmer-v2_200_amateur_uniform/seed2 --out results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dir: results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed0
        out: results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --policy results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed0 --out results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dir: results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed1
        out: results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --policy results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed1 --out results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dir: results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed2
        out: results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --policy results/models/bc/MO-Walker2d-v2_200_expert_uniform/seed2 --out results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dir: results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed0
        out: results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --policy results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed0 --out results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dir: results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed1
        out: results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --policy results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed1 --out results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dir: results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed2
        out: results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --policy results/models/bc/MO-Walker2d-v2_200_amateur_uniform/seed2 --out results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/bc.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      params:
      - config/config.yaml:
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  train_cql_p:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 0 --out results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 1 --out results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 2 --out results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 0 --out results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 1 --out results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 2 --out results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 0 --out results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 1 --out results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 2 --out results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 0 --out results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 1 --out results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 2 --out results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 0 --out results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 1 --out results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 2 --out results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 0 --out results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 1 --out results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 2 --out results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 0 --out results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 1 --out results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 2 --out results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 0 --out results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 1 --out results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 2 --out results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 0 --out results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 1 --out results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 2 --out results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 0 --out results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 1 --out results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 2 --out results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 0 --out results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 1 --out results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 2 --out results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --method cql_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 0 --out results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --method cql_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 1 --out results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --method cql_p --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 2 --out results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
    do:
      cmd: peda train ${item.args}
      deps:
      - src/peda/train.py
      - src/peda/datasets.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/cql.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dataset}
      - ${item.rtg}
      params:
      - config/config.yaml:
        - train
        - method_params.default
        - method_params.cql_p
      outs:
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      plots:
      - ${item.dir}/train_log.csv
  evaluate_cql_p:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dir: results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed0
        out: results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed0
        args: --policy results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed0 --out results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dir: results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed1
        out: results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed1
        args: --policy results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed1 --out results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dir: results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed2
        out: results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed2
        args: --policy results/models/cql_p/MO-Ant-v2_200_expert_uniform/seed2 --out results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dir: results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed0
        out: results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed0 --out results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dir: results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed1
        out: results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed1 --out results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dir: results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed2
        out: results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql_p/MO-Ant-v2_200_amateur_uniform/seed2 --out results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        out: results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --policy results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0 --out results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        out: results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --policy results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1 --out results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        out: results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --policy results/models/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2 --out results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        out: results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --out results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        out: results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --out results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dir: results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        out: results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --out results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dir: results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed0
        out: results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed0
        args: --policy results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed0 --out results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dir: results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed1
        out: results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed1
        args: --policy results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed1 --out results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dir: results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed2
        out: results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed2
        args: --policy results/models/cql_p/MO-Hopper-v2_200_expert_uniform/seed2 --out results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dir: results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0
        out: results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0 --out results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dir: results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1
        out: results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1 --out results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dir: results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2
        out: results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2 --out results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dir: results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed0
        out: results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed0
        args: --policy results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed0 --out results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dir: results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed1
        out: results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed1
        args: --policy results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed1 --out results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dir: results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed2
        out: results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed2
        args: --policy results/models/cql_p/MO-Hopper-v3_200_expert_uniform/seed2 --out results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dir: results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0
        out: results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --policy results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0 --out results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dir: results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1
        out: results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --policy results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1 --out results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dir: results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2
        out: results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --policy results/models/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2 --out results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dir: results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0
        out: results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --policy results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0 --out results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dir: results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1
        out: results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --policy results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1 --out results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dir: results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2
        out: results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --policy results/models/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2 --out results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dir: results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        out: results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0 --out results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dir: results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        out: results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1 --out results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dir: results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        out: results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2 --out results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dir: results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0
        out: results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --policy results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0 --out results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dir: results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1
        out: results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --policy results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1 --out results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dir: results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2
        out: results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --policy results/models/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2 --out results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dir: results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        out: results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0 --out results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dir: results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        out: results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1 --out results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dir: results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        out: results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2 --out results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/cql.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      params:
      - config/config.yaml:
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  train_cql:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Ant-v2_200_expert_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 0 --out results/models/cql/MO-Ant-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Ant-v2_200_expert_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 1 --out results/models/cql/MO-Ant-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Ant-v2_200_expert_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_expert_uniform.json --seed 2 --out results/models/cql/MO-Ant-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Ant-v2_200_amateur_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 0 --out results/models/cql/MO-Ant-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Ant-v2_200_amateur_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 1 --out results/models/cql/MO-Ant-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Ant-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Ant-v2_200_amateur_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Ant-v2_200_amateur_uniform.json --seed 2 --out results/models/cql/MO-Ant-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 0 --out results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 1 --out results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json
        dir: results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_expert_uniform.json --seed 2 --out results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 0 --out results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 1 --out results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-HalfCheetah-v2_200_amateur_uniform.json --seed 2 --out results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Hopper-v2_200_expert_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 0 --out results/models/cql/MO-Hopper-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Hopper-v2_200_expert_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 1 --out results/models/cql/MO-Hopper-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Hopper-v2_200_expert_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_expert_uniform.json --seed 2 --out results/models/cql/MO-Hopper-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 0 --out results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 1 --out results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v2_200_amateur_uniform.json --seed 2 --out results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/cql/MO-Hopper-v3_200_expert_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 0 --out results/models/cql/MO-Hopper-v3_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/cql/MO-Hopper-v3_200_expert_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 1 --out results/models/cql/MO-Hopper-v3_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_expert_uniform.json
        dir: results/models/cql/MO-Hopper-v3_200_expert_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_expert_uniform.json --seed 2 --out results/models/cql/MO-Hopper-v3_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 0 --out results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 1 --out results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        rtg: results/rtg/MO-Hopper-v3_200_amateur_uniform.json
        dir: results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --rtg results/rtg/MO-Hopper-v3_200_amateur_uniform.json --seed 2 --out results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 0 --out results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 1 --out results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_expert_uniform.json --seed 2 --out results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 0 --out results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 1 --out results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Swimmer-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Swimmer-v2_200_amateur_uniform.json --seed 2 --out results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 0 --out results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 1 --out results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_expert_uniform.json
        dir: results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_expert_uniform.json --seed 2 --out results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --method cql --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 0 --out results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed0 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --method cql --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 1 --out results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed1 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        rtg: results/rtg/MO-Walker2d-v2_200_amateur_uniform.json
        dir: results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --method cql --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --rtg results/rtg/MO-Walker2d-v2_200_amateur_uniform.json --seed 2 --out results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed2 --profile default --set steps=500 --device cpu --threads 1 --no-resume --no-progress
    do:
      cmd: peda train ${item.args}
      deps:
      - src/peda/train.py
      - src/peda/datasets.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/cql.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dataset}
      - ${item.rtg}
      params:
      - config/config.yaml:
        - train
        - method_params.default
        - method_params.cql
      outs:
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      plots:
      - ${item.dir}/train_log.csv
  evaluate_cql:
    foreach:
      MO-Ant-v2_200_expert_uniform-seed0:
        dir: results/models/cql/MO-Ant-v2_200_expert_uniform/seed0
        out: results/eval/cql/MO-Ant-v2_200_expert_uniform/seed0
        args: --policy results/models/cql/MO-Ant-v2_200_expert_uniform/seed0 --out results/eval/cql/MO-Ant-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed1:
        dir: results/models/cql/MO-Ant-v2_200_expert_uniform/seed1
        out: results/eval/cql/MO-Ant-v2_200_expert_uniform/seed1
        args: --policy results/models/cql/MO-Ant-v2_200_expert_uniform/seed1 --out results/eval/cql/MO-Ant-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_expert_uniform-seed2:
        dir: results/models/cql/MO-Ant-v2_200_expert_uniform/seed2
        out: results/eval/cql/MO-Ant-v2_200_expert_uniform/seed2
        args: --policy results/models/cql/MO-Ant-v2_200_expert_uniform/seed2 --out results/eval/cql/MO-Ant-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed0:
        dir: results/models/cql/MO-Ant-v2_200_amateur_uniform/seed0
        out: results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql/MO-Ant-v2_200_amateur_uniform/seed0 --out results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed1:
        dir: results/models/cql/MO-Ant-v2_200_amateur_uniform/seed1
        out: results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql/MO-Ant-v2_200_amateur_uniform/seed1 --out results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform-seed2:
        dir: results/models/cql/MO-Ant-v2_200_amateur_uniform/seed2
        out: results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql/MO-Ant-v2_200_amateur_uniform/seed2 --out results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed0:
        dir: results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0
        out: results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0
        args: --policy results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0 --out results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed1:
        dir: results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1
        out: results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1
        args: --policy results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1 --out results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform-seed2:
        dir: results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2
        out: results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2
        args: --policy results/models/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2 --out results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed0:
        dir: results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        out: results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0 --out results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed1:
        dir: results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        out: results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1 --out results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform-seed2:
        dir: results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        out: results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2 --out results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed0:
        dir: results/models/cql/MO-Hopper-v2_200_expert_uniform/seed0
        out: results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed0
        args: --policy results/models/cql/MO-Hopper-v2_200_expert_uniform/seed0 --out results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed1:
        dir: results/models/cql/MO-Hopper-v2_200_expert_uniform/seed1
        out: results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed1
        args: --policy results/models/cql/MO-Hopper-v2_200_expert_uniform/seed1 --out results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform-seed2:
        dir: results/models/cql/MO-Hopper-v2_200_expert_uniform/seed2
        out: results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed2
        args: --policy results/models/cql/MO-Hopper-v2_200_expert_uniform/seed2 --out results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed0:
        dir: results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed0
        out: results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed0 --out results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed1:
        dir: results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed1
        out: results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed1 --out results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform-seed2:
        dir: results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed2
        out: results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql/MO-Hopper-v2_200_amateur_uniform/seed2 --out results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed0:
        dir: results/models/cql/MO-Hopper-v3_200_expert_uniform/seed0
        out: results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed0
        args: --policy results/models/cql/MO-Hopper-v3_200_expert_uniform/seed0 --out results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed1:
        dir: results/models/cql/MO-Hopper-v3_200_expert_uniform/seed1
        out: results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed1
        args: --policy results/models/cql/MO-Hopper-v3_200_expert_uniform/seed1 --out results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform-seed2:
        dir: results/models/cql/MO-Hopper-v3_200_expert_uniform/seed2
        out: results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed2
        args: --policy results/models/cql/MO-Hopper-v3_200_expert_uniform/seed2 --out results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed0:
        dir: results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed0
        out: results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed0
        args: --policy results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed0 --out results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed0.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed1:
        dir: results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed1
        out: results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed1
        args: --policy results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed1 --out results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed1.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform-seed2:
        dir: results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed2
        out: results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed2
        args: --policy results/models/cql/MO-Hopper-v3_200_amateur_uniform/seed2 --out results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed2.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed0:
        dir: results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed0
        out: results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed0
        args: --policy results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed0 --out results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed1:
        dir: results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed1
        out: results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed1
        args: --policy results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed1 --out results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform-seed2:
        dir: results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed2
        out: results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed2
        args: --policy results/models/cql/MO-Swimmer-v2_200_expert_uniform/seed2 --out results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed0:
        dir: results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed0
        out: results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed0 --out results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed1:
        dir: results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed1
        out: results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed1 --out results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform-seed2:
        dir: results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed2
        out: results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql/MO-Swimmer-v2_200_amateur_uniform/seed2 --out results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed0:
        dir: results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed0
        out: results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed0
        args: --policy results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed0 --out results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed1:
        dir: results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed1
        out: results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed1
        args: --policy results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed1 --out results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform-seed2:
        dir: results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed2
        out: results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed2
        args: --policy results/models/cql/MO-Walker2d-v2_200_expert_uniform/seed2 --out results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed0:
        dir: results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed0
        out: results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed0
        args: --policy results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed0 --out results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed0.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed1:
        dir: results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed1
        out: results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed1
        args: --policy results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed1 --out results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed1.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform-seed2:
        dir: results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed2
        out: results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed2
        args: --policy results/models/cql/MO-Walker2d-v2_200_amateur_uniform/seed2 --out results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed2.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/rtg.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - src/peda/methods/cql.py
      - src/peda/methods/__init__.py
      - src/peda/methods/artifact.py
      - src/peda/methods/base.py
      - src/peda/methods/data.py
      - src/peda/methods/nets.py
      - src/peda/methods/optim.py
      - src/peda/methods/registry.py
      - ${item.dir}/policy.json
      - ${item.dir}/model.safetensors
      params:
      - config/config.yaml:
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  evaluate_behavior:
    foreach:
      MO-Ant-v2_200_expert_uniform:
        env: MO-Ant-v2
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5
        out: results/eval/behavior/MO-Ant-v2_200_expert_uniform
        args: --env MO-Ant-v2 --quality expert --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_expert_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Ant-v2_200_expert_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Ant-v2_200_amateur_uniform:
        env: MO-Ant-v2
        dataset: data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5
        out: results/eval/behavior/MO-Ant-v2_200_amateur_uniform
        args: --env MO-Ant-v2 --quality amateur --dataset data/d4morl/MO-Ant-v2/MO-Ant-v2_200_amateur_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Ant-v2_200_amateur_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_expert_uniform:
        env: MO-HalfCheetah-v2
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5
        out: results/eval/behavior/MO-HalfCheetah-v2_200_expert_uniform
        args: --env MO-HalfCheetah-v2 --quality expert --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_expert_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-HalfCheetah-v2_200_expert_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-HalfCheetah-v2_200_amateur_uniform:
        env: MO-HalfCheetah-v2
        dataset: data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5
        out: results/eval/behavior/MO-HalfCheetah-v2_200_amateur_uniform
        args: --env MO-HalfCheetah-v2 --quality amateur --dataset data/d4morl/MO-HalfCheetah-v2/MO-HalfCheetah-v2_200_amateur_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-HalfCheetah-v2_200_amateur_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_expert_uniform:
        env: MO-Hopper-v2
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5
        out: results/eval/behavior/MO-Hopper-v2_200_expert_uniform
        args: --env MO-Hopper-v2 --quality expert --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Hopper-v2_200_expert_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v2_200_amateur_uniform:
        env: MO-Hopper-v2
        dataset: data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5
        out: results/eval/behavior/MO-Hopper-v2_200_amateur_uniform
        args: --env MO-Hopper-v2 --quality amateur --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_amateur_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Hopper-v2_200_amateur_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_expert_uniform:
        env: MO-Hopper-v3
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5
        out: results/eval/behavior/MO-Hopper-v3_200_expert_uniform
        args: --env MO-Hopper-v3 --quality expert --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_expert_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Hopper-v3_200_expert_uniform.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Hopper-v3_200_amateur_uniform:
        env: MO-Hopper-v3
        dataset: data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5
        out: results/eval/behavior/MO-Hopper-v3_200_amateur_uniform
        args: --env MO-Hopper-v3 --quality amateur --dataset data/d4morl/MO-Hopper-v3/MO-Hopper-v3_200_amateur_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Hopper-v3_200_amateur_uniform.json --divisions 6 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_expert_uniform:
        env: MO-Swimmer-v2
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5
        out: results/eval/behavior/MO-Swimmer-v2_200_expert_uniform
        args: --env MO-Swimmer-v2 --quality expert --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_expert_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Swimmer-v2_200_expert_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Swimmer-v2_200_amateur_uniform:
        env: MO-Swimmer-v2
        dataset: data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5
        out: results/eval/behavior/MO-Swimmer-v2_200_amateur_uniform
        args: --env MO-Swimmer-v2 --quality amateur --dataset data/d4morl/MO-Swimmer-v2/MO-Swimmer-v2_200_amateur_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Swimmer-v2_200_amateur_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_expert_uniform:
        env: MO-Walker2d-v2
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5
        out: results/eval/behavior/MO-Walker2d-v2_200_expert_uniform
        args: --env MO-Walker2d-v2 --quality expert --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_expert_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Walker2d-v2_200_expert_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
      MO-Walker2d-v2_200_amateur_uniform:
        env: MO-Walker2d-v2
        dataset: data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5
        out: results/eval/behavior/MO-Walker2d-v2_200_amateur_uniform
        args: --env MO-Walker2d-v2 --quality amateur --dataset data/d4morl/MO-Walker2d-v2/MO-Walker2d-v2_200_amateur_uniform.h5 --behavior-dir data/behavior --out results/eval/behavior/MO-Walker2d-v2_200_amateur_uniform.json --divisions 25 --episodes 3 --aggregate median --seed 0 --no-progress
    do:
      cmd: peda evaluate-behavior ${item.args}
      deps:
      - src/peda/evaluate.py
      - src/peda/collect.py
      - src/peda/metrics.py
      - src/peda/preferences.py
      - src/peda/datasets.py
      - src/peda/behavior/ensemble.py
      - src/peda/envs/__init__.py
      - src/peda/envs/batched.py
      - src/peda/envs/mo_env.py
      - src/peda/envs/models.py
      - src/peda/envs/tasks.py
      - data/behavior/${item.env}/ensemble.json
      - data/behavior/${item.env}/policies.npz
      - ${item.dataset}
      params:
      - config/config.yaml:
        - behavior.dir
        - eval
      outs:
      - ${item.out}.npz
      metrics:
      - ${item.out}.json
  tables:
    cmd: peda tables --eval-dir results/eval --out-dir results/tables --envs MO-Ant-v2 MO-HalfCheetah-v2 MO-Hopper-v2 MO-Hopper-v3 MO-Swimmer-v2 MO-Walker2d-v2 --methods modt_p modt morvs_p morvs bc_p bc cql_p cql --qualities expert amateur --dists uniform --n-traj 200 --seeds 0 1 2
    deps:
    - src/peda/report/tables.py
    - src/peda/report/cli.py
    - src/peda/anchors.py
    - src/peda/evaluate.py
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/behavior/MO-Ant-v2_200_expert_uniform.json
    - results/eval/behavior/MO-Ant-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-HalfCheetah-v2_200_expert_uniform.json
    - results/eval/behavior/MO-HalfCheetah-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-Hopper-v2_200_expert_uniform.json
    - results/eval/behavior/MO-Hopper-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-Hopper-v3_200_expert_uniform.json
    - results/eval/behavior/MO-Hopper-v3_200_amateur_uniform.json
    - results/eval/behavior/MO-Swimmer-v2_200_expert_uniform.json
    - results/eval/behavior/MO-Swimmer-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-Walker2d-v2_200_expert_uniform.json
    - results/eval/behavior/MO-Walker2d-v2_200_amateur_uniform.json
    params:
    - config/config.yaml:
      - envs
      - methods
      - seeds
      - datasets.n_traj
      - datasets.qualities
      - datasets.dists
    outs:
    - results/tables
  plots:
    cmd: peda plots --eval-dir results/eval --out-dir results/plots --envs MO-Ant-v2 MO-HalfCheetah-v2 MO-Hopper-v2 MO-Hopper-v3 MO-Swimmer-v2 MO-Walker2d-v2 --methods modt_p modt morvs_p morvs bc_p bc cql_p cql --qualities expert amateur --dists uniform --n-traj 200 --seeds 0 1 2
    deps:
    - src/peda/report/plots.py
    - src/peda/report/tables.py
    - src/peda/report/cli.py
    - src/peda/metrics.py
    - src/peda/evaluate.py
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed0.npz
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed1.npz
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Ant-v2_200_expert_uniform/seed2.npz
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Ant-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.npz
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.npz
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.npz
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed0.npz
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed1.npz
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Hopper-v2_200_expert_uniform/seed2.npz
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Hopper-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed0.npz
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed1.npz
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Hopper-v3_200_expert_uniform/seed2.npz
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed0.npz
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed1.npz
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Hopper-v3_200_amateur_uniform/seed2.npz
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed0.npz
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed1.npz
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Swimmer-v2_200_expert_uniform/seed2.npz
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Swimmer-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed0.npz
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed1.npz
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/modt_p/MO-Walker2d-v2_200_expert_uniform/seed2.npz
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/modt_p/MO-Walker2d-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed0.npz
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed1.npz
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Ant-v2_200_expert_uniform/seed2.npz
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Ant-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed0.npz
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed1.npz
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-HalfCheetah-v2_200_expert_uniform/seed2.npz
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-HalfCheetah-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed0.npz
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed1.npz
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Hopper-v2_200_expert_uniform/seed2.npz
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Hopper-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed0.npz
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed1.npz
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Hopper-v3_200_expert_uniform/seed2.npz
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed0.npz
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed1.npz
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Hopper-v3_200_amateur_uniform/seed2.npz
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed0.npz
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed1.npz
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Swimmer-v2_200_expert_uniform/seed2.npz
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Swimmer-v2_200_amateur_uniform/seed2.npz
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed0.npz
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed1.npz
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/modt/MO-Walker2d-v2_200_expert_uniform/seed2.npz
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed0.npz
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed1.npz
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/modt/MO-Walker2d-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Ant-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Ant-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Hopper-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Hopper-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed0.npz
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed1.npz
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Hopper-v3_200_expert_uniform/seed2.npz
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed0.npz
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed1.npz
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Hopper-v3_200_amateur_uniform/seed2.npz
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Swimmer-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs_p/MO-Walker2d-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Ant-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Ant-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-HalfCheetah-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Hopper-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Hopper-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed0.npz
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed1.npz
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Hopper-v3_200_expert_uniform/seed2.npz
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed0.npz
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed1.npz
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Hopper-v3_200_amateur_uniform/seed2.npz
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Swimmer-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Swimmer-v2_200_amateur_uniform/seed2.npz
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed0.npz
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed1.npz
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/morvs/MO-Walker2d-v2_200_expert_uniform/seed2.npz
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed0.npz
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed1.npz
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/morvs/MO-Walker2d-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed0.npz
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed1.npz
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Ant-v2_200_expert_uniform/seed2.npz
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Ant-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.npz
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.npz
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.npz
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed0.npz
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed1.npz
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Hopper-v2_200_expert_uniform/seed2.npz
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Hopper-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed0.npz
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed1.npz
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Hopper-v3_200_expert_uniform/seed2.npz
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed0.npz
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed1.npz
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Hopper-v3_200_amateur_uniform/seed2.npz
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0.npz
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed1.npz
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Swimmer-v2_200_expert_uniform/seed2.npz
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Swimmer-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed0.npz
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed1.npz
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/bc_p/MO-Walker2d-v2_200_expert_uniform/seed2.npz
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/bc_p/MO-Walker2d-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed0.npz
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed1.npz
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Ant-v2_200_expert_uniform/seed2.npz
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Ant-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed0.npz
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed1.npz
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-HalfCheetah-v2_200_expert_uniform/seed2.npz
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-HalfCheetah-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed0.npz
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed1.npz
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Hopper-v2_200_expert_uniform/seed2.npz
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Hopper-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed0.npz
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed1.npz
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Hopper-v3_200_expert_uniform/seed2.npz
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed0.npz
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed1.npz
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Hopper-v3_200_amateur_uniform/seed2.npz
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed0.npz
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed1.npz
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Swimmer-v2_200_expert_uniform/seed2.npz
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Swimmer-v2_200_amateur_uniform/seed2.npz
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed0.npz
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed1.npz
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/bc/MO-Walker2d-v2_200_expert_uniform/seed2.npz
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed0.npz
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed1.npz
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/bc/MO-Walker2d-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed0.npz
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed1.npz
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Ant-v2_200_expert_uniform/seed2.npz
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Ant-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed0.npz
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed1.npz
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_expert_uniform/seed2.npz
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-HalfCheetah-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed0.npz
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed1.npz
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Hopper-v2_200_expert_uniform/seed2.npz
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Hopper-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed0.npz
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed1.npz
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Hopper-v3_200_expert_uniform/seed2.npz
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed0.npz
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed1.npz
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Hopper-v3_200_amateur_uniform/seed2.npz
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed0.npz
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed1.npz
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Swimmer-v2_200_expert_uniform/seed2.npz
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Swimmer-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed0.npz
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed1.npz
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/cql_p/MO-Walker2d-v2_200_expert_uniform/seed2.npz
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/cql_p/MO-Walker2d-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed0.npz
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed1.npz
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Ant-v2_200_expert_uniform/seed2.npz
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Ant-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed0.npz
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed1.npz
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-HalfCheetah-v2_200_expert_uniform/seed2.npz
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-HalfCheetah-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed0.npz
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed1.npz
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Hopper-v2_200_expert_uniform/seed2.npz
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Hopper-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed0.npz
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed1.npz
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Hopper-v3_200_expert_uniform/seed2.npz
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed0.npz
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed1.npz
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Hopper-v3_200_amateur_uniform/seed2.npz
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed0.npz
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed1.npz
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Swimmer-v2_200_expert_uniform/seed2.npz
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Swimmer-v2_200_amateur_uniform/seed2.npz
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed0.json
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed0.npz
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed1.json
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed1.npz
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed2.json
    - results/eval/cql/MO-Walker2d-v2_200_expert_uniform/seed2.npz
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed0.json
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed0.npz
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed1.json
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed1.npz
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed2.json
    - results/eval/cql/MO-Walker2d-v2_200_amateur_uniform/seed2.npz
    - results/eval/behavior/MO-Ant-v2_200_expert_uniform.json
    - results/eval/behavior/MO-Ant-v2_200_expert_uniform.npz
    - results/eval/behavior/MO-Ant-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-Ant-v2_200_amateur_uniform.npz
    - results/eval/behavior/MO-HalfCheetah-v2_200_expert_uniform.json
    - results/eval/behavior/MO-HalfCheetah-v2_200_expert_uniform.npz
    - results/eval/behavior/MO-HalfCheetah-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-HalfCheetah-v2_200_amateur_uniform.npz
    - results/eval/behavior/MO-Hopper-v2_200_expert_uniform.json
    - results/eval/behavior/MO-Hopper-v2_200_expert_uniform.npz
    - results/eval/behavior/MO-Hopper-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-Hopper-v2_200_amateur_uniform.npz
    - results/eval/behavior/MO-Hopper-v3_200_expert_uniform.json
    - results/eval/behavior/MO-Hopper-v3_200_expert_uniform.npz
    - results/eval/behavior/MO-Hopper-v3_200_amateur_uniform.json
    - results/eval/behavior/MO-Hopper-v3_200_amateur_uniform.npz
    - results/eval/behavior/MO-Swimmer-v2_200_expert_uniform.json
    - results/eval/behavior/MO-Swimmer-v2_200_expert_uniform.npz
    - results/eval/behavior/MO-Swimmer-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-Swimmer-v2_200_amateur_uniform.npz
    - results/eval/behavior/MO-Walker2d-v2_200_expert_uniform.json
    - results/eval/behavior/MO-Walker2d-v2_200_expert_uniform.npz
    - results/eval/behavior/MO-Walker2d-v2_200_amateur_uniform.json
    - results/eval/behavior/MO-Walker2d-v2_200_amateur_uniform.npz
    params:
    - config/config.yaml:
      - envs
      - methods
      - seeds
      - datasets.n_traj
      - datasets.qualities
      - datasets.dists
    outs:
    - results/plots
