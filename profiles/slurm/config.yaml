# snakemake --profile profiles/slurm   (config/paper.yaml on a SLURM cluster)
# Used together with the workflow profile profiles/default (checksums, rerun rules), which
# Snakemake loads too. Leave `cores` unset: it would cap every cluster job's threads.
# Needs snakemake-executor-plugin-slurm (environment.txt) and a shared filesystem; run it
# from a login node inside `screen`/`tmux`: this process only submits and watches jobs.
# Partition, account and GPU names are site-specific: edit them here, or override one on
# the command line, e.g. --set-resources 'train_modt_p:slurm_partition="gpu-a100"'.
executor: slurm
configfile: config/paper.yaml
jobs: 200                       # jobs queued or running at once
keep-going: true                # one failed job does not stop the others
retries: 1                      # e.g. a node failure
latency-wait: 60                # shared filesystems are slow to show new files

# Fallbacks; each rule's mem_mb/runtime come from the config's `resources:` (config/paper.yaml)
# and its cpus from the config's `threads:`.
default-resources:
  slurm_partition: "cpu"
  # slurm_account: "myproject"  # if your site requires one
  mem_mb: 4000
  runtime: 120

# Per-rule resources. The transformers get a GPU (registered with gpu=True, and
# paper.yaml's train.gpu asks for it); the MLP methods train well on CPUs.
set-resources:
  train_modt_p:
    slurm_partition: "gpu"
    gpu: 1
  train_modt:
    slurm_partition: "gpu"
    gpu: 1
  dataset_stats:
    mem_mb: 32000
