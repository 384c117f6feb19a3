# The default config plus PRMORL (docs/methods.md "PRMORL") and its two ablations in every
# table and plot, beside the paper's methods. After a default run only PRMORL's jobs run:
#   snakemake --cores 2 results/tables --configfile config/prmorl.yaml
# Everything not set here is config/config.yaml's (`extends:`; docs/workflow.md "Configs").
extends: config.yaml

methods: [modt_p, modt, morvs_p, morvs, bc_p, bc, cql_p, cql,
          prmorl, prmorl_nofilter, prmorl_noadapt]

# Merged into config.yaml's, key by key. The steps are the PRMORL study's 95 % rule (paper
# 1M); the rest is sized like CQL's.
method_params:
  prmorl: {steps: 3000, batch_size: 64, hidden: 128, lr: 0.001, critic_lr: 0.001,
           adapt_rounds: 1}
  prmorl_nofilter: {steps: 3000, batch_size: 64, hidden: 128, lr: 0.001, critic_lr: 0.001,
                    adapt_rounds: 1}
  prmorl_noadapt: {steps: 3000, batch_size: 64, hidden: 128, lr: 0.001, critic_lr: 0.001,
                   adapt_rounds: 1}
