# The default config plus PRMORL (docs/methods.md "PRMORL") and its two ablations in every
# table and plot, beside the paper's methods. After a default run only PRMORL's jobs run:
#   snakemake --cores 2 results/tables --configfile config/prmorl.yaml
# Everything not set here is config/config.yaml's (`extends:`; docs/workflow.md "Configs").
extends: config.yaml

methods: [modt_p, modt, morvs_p, morvs, bc_p, bc, cql_p, cql,
          prmorl, prmorl_nofilter, prmorl_noadapt]

method_params:                  # merged into config.yaml's, key by key
  prmorl: &prmorl_budget {steps: 3000}   # the 95 % rule (studies/prmorl); paper 1M
  prmorl_nofilter: *prmorl_budget
  prmorl_noadapt: *prmorl_budget
