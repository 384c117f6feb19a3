# snakemake --profile profiles/smoke    (CI: every stage at toy size)
# Used together with the workflow profile profiles/default (checksums, rerun rules).
configfile: config/smoke.yaml
cores: 2
