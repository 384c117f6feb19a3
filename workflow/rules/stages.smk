# Every stage's rules, made from its record in src/peda/workflow/stages.py (one `Rule` each;
# a method stage has one per configured method, the ablations' and OOD ones included):
# inputs (the record's, plus the stage's code files), outputs, the resolved flags as
# `params` (a changed value reruns exactly the jobs that read it), log, benchmark, threads
# and resources from the config, and `peda COMMAND --config CONFIG` plus the job's
# selection flags as the command. A stage added with `peda.workflow.stages.register` gets
# its rule here too.

import re as _re

from peda.workflow.stages import input_fields


def _wildcards(wc):
    return dict(wc.items())


def _to_snakemake(value):
    """A record's input: a pattern or paths as they are, a function of the wildcards dict
    as a function of Snakemake's wildcards."""
    return (lambda wc, f=value: f(_wildcards(wc))) if callable(value) else value


def _as_shell(pattern):
    # "{base}_{kind}" -> "{wildcards.base}_{wildcards.kind}"
    return _re.sub(r"\{(\w+)\}", r"{wildcards.\1}", pattern)


def stage_rule(stage, spec, method=None):
    """The Snakemake rule of ``spec``, one of ``stage``'s rules (for ``method``)."""
    def named(text):
        return text.replace("{method}", method) if method else text

    name, log = named(spec.name), named(spec.log)
    outs = spec.outputs(PLAN, method) if callable(spec.outputs) else list(
        spec.outputs or stage.outputs)
    if spec.inputs is not None:
        ins = {k: _to_snakemake(v) for k, v in spec.inputs(PLAN, method).items()}
    else:
        ins = {f"input{i}": lambda wc, p=p: p.format(**input_fields(_wildcards(wc)))
               for i, p in enumerate(stage.inputs)}
    selection = spec.selection
    if selection is None:
        selection = {w: f"{{{w}}}" for w in stage.wildcards
                     if w != "method" and any(f"{{{w}}}" in o for o in outs)}
    if spec.directory:
        outs = [directory(outs[0])]
        if spec.report:
            kw = dict(spec.report)
            outs = [report(outs[0], caption=caption(kw.pop("caption")), **kw)]

    flags, recorded = [], {}
    for w in stage.wildcards:
        flag = "--" + w.replace("_", "-")
        if w == "method" and method:
            flags.append(f"{flag} {method}")
        elif w in selection and callable(selection[w]):
            # `params.name` for a dataset: the name a job's command says (and Snakemake
            # records, so that the rule's code and params match earlier runs).
            key = "name" if w == "dataset" else w
            recorded[key] = lambda wc, f=selection[w]: f(PLAN, _wildcards(wc))
            flags.append(f"{flag} {{params.{key}}}")
        elif w in selection:
            flags.append(f"{flag} {_as_shell(selection[w])}")

    def job_selection(wc):
        out = {"method": method} if method else {}
        for w, how in selection.items():
            out[w] = how(PLAN, _wildcards(wc)) if callable(how) else how.format(**_wildcards(wc))
        return out

    command = " ".join([f"peda {stage.command} --config {{params.config}}", *flags])

    rule:
        name:
            name
        input:
            **ins,
            code=PLAN.sources(stage.name, method),
        output:
            outs,
        params:
            config=CONFIG,
            resolved=lambda wc: resolved_args(stage.command, PLAN, **job_selection(wc)),
            **recorded,
        log:
            log_path(log),
        benchmark:
            benchmark_path(log)
        threads: PLAN.threads(stage.name)
        resources:
            **PLAN.resources(stage.name, method),
        wildcard_constraints:
            **spec.wildcard_constraints,
        localrule: spec.local
        conda:
            PEDA_ENV
        shell:
            command + " > {log} 2>&1"

    workflow.get_rule(name).docstring = spec.doc or None


for _stage in STAGES.values():
    for _spec in _stage.snakemake_rules():
        if _stage.method:
            for _method in PLAN.all_method_names:   # the ablations' too
                stage_rule(_stage, _spec, _method)
        else:
            stage_rule(_stage, _spec)
