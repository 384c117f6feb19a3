#!/usr/bin/env bash
# Continue training the shipped behaviour ensembles, round by round, resumably.
#
#   scripts/continue_behavior_training.sh [TARGET_STEPS_PER_WEIGHT]    (default 1000000)
#
# Two queues (one per core), niced so interactive work keeps priority. Each call of
# train-behavior resumes from data/behavior_train/{env}/ (checkpoints + archive; unpacked
# first from data/behavior_train.tar.gz, the shipped state, where the folder is absent),
# trains every weight up to the next round, then the env's extra runs (behavior_runs= in
# its module, src/peda/envs/d4morl/; data/behavior_train/{env}@{run}/) to their budgets, and
# rewrites data/behavior/{env}/ at the end from the pooled archives.
# At the end the work directory is packed again into data/behavior_train.tar.gz (peda
# behavior-pack); commit it and data/behavior. Rerun this script after an interruption:
# nothing is lost but the last < 50k steps of the weight in progress.
set -euo pipefail
cd "$(dirname "$0")/.."
# the logs below go into the work directory, so it must exist (unpacked) before the first run
python -c 'from peda.behavior.train import unpack_work_dir; unpack_work_dir("data/behavior_train")'
TARGET=${1:-1000000}
ROUND=250000
run() {  # env steps_per_weight round_steps
  nice -n 15 python -m peda.behavior.cli train-behavior --env "$1" --steps-per-weight "$2" \
    --round-steps "$3" --snapshot-every 50000 --no-progress >> "data/behavior_train/$1.log" 2>&1
}
queue() {
  for ((t = ROUND; t <= TARGET; t += ROUND)); do
    for env in "$@"; do
      if [ "$env" = MO-Hopper-v3 ]; then
        run "$env" $((t / 2)) $((ROUND / 2))   # 15 weights: half a round each
      else
        run "$env" "$t" "$ROUND"
      fi
    done
  done
}
# Hopper-3obj starts from the MO-Hopper-v2 policies (init_from), so it queues behind them.
queue MO-Hopper-v2 MO-Hopper-v3 MO-Ant-v2 &
queue MO-Walker2d-v2 MO-Swimmer-v2 MO-HalfCheetah-v2 &
wait
python -m peda.behavior.cli behavior-pack --work-dir data/behavior_train
