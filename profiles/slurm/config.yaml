# snakemake --profile profiles/slurm   (config/paper.yaml on a SLURM cluster; docs/workflow.md)
# Used together with the workflow profile profiles/default (checksums, rerun rules), which
# Snakemake loads too. Leave `cores` unset: it would cap every cluster job's threads.
# Needs snakemake-executor-plugin-slurm (environment.txt) and a shared filesystem; run it
# from a login node inside `screen`/`tmux`: this process only submits and watches jobs.
#
# Nothing here is site-specific and no rule's resources are set here: memory, wall time,
# CPUs and GPUs come from the config (`resources:`, `threads:`, `train.gpu`), account and
# partition from its `slurm:` block (unset: the site's defaults). A command-line
# --set-resources RULE:... replaces what this file sets for RULE; since this file sets
# none, it only adds to (or overrides) the config's values for that rule.
executor: slurm
configfile: config/paper.yaml
jobs: 200                       # jobs queued or running at once
keep-going: true                # one failed job does not stop the others
# A failed job (node failure, out of memory, time limit, scancel) is resubmitted twice;
# each attempt asks for more memory and time (src/peda/workflow/plan.py, Plan.resources).
retries: 2
latency-wait: 60                # shared filesystems are slow to show new files
# Job states from squeue, which works with and without SLURM accounting (sacct fails
# where accounting is off, and the run would wait forever). The plugin itself switches to
# sacct where squeue forgets finished jobs too soon (MinJobAge under 2 minutes).
slurm-status-command: squeue
# Keep each job's SLURM output (.snakemake/slurm_logs/rule_RULE/WILDCARDS/JOBID.log) also
# after success; the plugin deletes the ones older than 10 days.
slurm-keep-successful-logs: true
