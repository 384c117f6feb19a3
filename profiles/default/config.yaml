# The workflow profile: Snakemake loads it on every run of this workflow (unless
# `--workflow-profile none`), also under `--profile profiles/smoke` or `profiles/slurm`, and
# its values then win over theirs. So it holds only what is right everywhere; in particular
# no `cores`, which would also cap the threads of cluster jobs: say `--cores 2` locally.
printshellcmds: true
show-failed-logs: true
# A job killed half-way is rerun (its outputs deleted first), not reported as "incomplete".
rerun-incomplete: true
# Content, not timestamps: an input newer than its job's outputs reruns the job only when its
# checksum differs from the one recorded at the last run. Snakemake records and compares
# checksums only for files up to this size (default 1 MB); datasets and weights are larger,
# so without this a `touch`, a copy or a fresh checkout would rebuild everything.
max-checksum-file-size: 100000000000
# mtime (with the checksum check above), changed params (each job's command line is a
# param), a changed set of input files (e.g. a new method in the tables), changed rule code.
rerun-triggers: [mtime, params, input, software-env, code]
