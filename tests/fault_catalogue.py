"""The fault catalogue: every fault a user can cause, on every stage that can meet it.

tests/test_fault_harness.py runs each case through the real command line (``python -m
peda``) in a copy of a small workspace and asserts what the case promises: the exit status,
one stderr line ``peda STAGE: error: ...`` (or the interrupted line) matching ``see``, no
traceback, no temporary file, and every file that was there before (inputs and earlier
outputs) unchanged, bytes and modification time. The faults that other tests check (in
process, or at points of a run the campaign does not reach) are entries of a second kind,
:class:`Checked`, each naming the pytest node ids that run it. The whole of docs/faults.md is
rendered from this catalogue (``python -m tests.fault_catalogue --write``) and tests check
that the page is what it renders and that every test it names is collected, so a row there
exists only where its case runs.

A case whose behaviour another branch of issue 44 delivers names it in ``needs``; the harness
skips it while that name is in :data:`PENDING`.
"""

from __future__ import annotations

import re
import sys
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

#: Branches whose behaviour is not on this one yet: their cases are skipped.
PENDING: set[str] = set()

SWIMMER = "MO-Swimmer-v2"
NAME = f"{SWIMMER}_4_expert_uniform"
#: The workspace's dataset, pickle and tiny bc_p model (tests/test_fault_harness.py builds them).
DATASET = f"in/{NAME}.h5"
PICKLE = f"in/{NAME}.pkl"
#: The results tree of tests/test_tables.py's write_synthetic_results.
SELECTION = ["--envs", "MO-Swimmer-v2", "MO-Hopper-v2", "--methods", "bc_p", "modt_p",
             "--qualities", "expert", "--dists", "uniform", "--n-traj", "100", "--seeds", "0"]
#: ood-report's inputs: the complete dataset and its variants where the workflow keeps them
#: (data/d4morl, docs/evaluation.md), and tests/test_ood.py's hand-made results of that size.
OOD_N = 10
OOD_DATASET = f"data/d4morl/{SWIMMER}/{SWIMMER}_{OOD_N}_expert_uniform.h5"
OOD_VARIANT = OOD_DATASET.replace(".h5", "_trimmed.h5")
#: train-behavior at toy size.
TINY_PPO = ("--steps-per-weight", "64", "--snapshot-every", "64", "--n-envs", "1", "--n-steps",
            "64", "--batch-size", "64", "--n-epochs", "1", "--eval-episodes", "1", "--weights",
            "1,0", "0,1")
#: bc_p at toy size: two steps.
TINY_BC = {"steps": "2", "hidden": "64", "n_layer": "2", "batch_size": "64", "lr": "3e-3",
           "dropout": "0", "warmup_steps": "10", "context": "3", "log_every": "10"}


@dataclass(frozen=True)
class Stage:
    """One command: its arguments (``{out}`` is the output path; paths are relative to the
    workspace, the command's working directory), its output and whether that is a file."""

    argv: tuple[str, ...]
    out: str | None
    file_output: bool = True
    #: Added to the arguments of a case (run after the earlier output is there).
    again: tuple[str, ...] = ()
    #: A regular expression of the progress lines the stage writes to stderr as it works
    #: (not error lines).
    log: str | None = None


def _sets(values: dict) -> tuple[str, ...]:
    return tuple(a for k, v in values.items() for a in ("--set", f"{k}={v}"))


STAGES: dict[str, Stage] = {
    "collect": Stage(("collect", "--env", SWIMMER, "--quality", "expert", "--dist", "uniform",
                      "--n-traj", "4", "--seed", "0", "--behavior-dir", "in/behavior",
                      "--batch-size", "4", "--no-progress", "--out", "{out}"),
                     f"out/collect/{NAME}.h5"),
    "fit-rtg": Stage(("fit-rtg", "--dataset", DATASET, "--out", "{out}"), "out/fit-rtg/rtg.json"),
    "fit-front": Stage(("fit-front", "--dataset", DATASET, "--out", "{out}", "--steps", "2",
                        "--threads", "1"), "out/fit-front/front.safetensors"),
    "train": Stage(("train", "--method", "bc_p", "--dataset", DATASET, "--rtg", "in/rtg.json",
                    "--out", "{out}", "--device", "cpu", "--threads", "1", "--no-progress",
                    *_sets(TINY_BC)), "out/train/model", False),
    "evaluate": Stage(("evaluate", "--policy", "in/model", "--rtg", "in/rtg.json", "--out",
                       "{out}", "--divisions", "2", "--episodes", "1", "--no-progress"),
                      "out/evaluate/seed0.json"),
    "evaluate-behavior": Stage(("evaluate-behavior", "--env", SWIMMER, "--quality", "expert",
                                "--behavior-dir", "in/behavior", "--dataset", DATASET, "--out",
                                "{out}", "--divisions", "2", "--episodes", "1", "--no-progress"),
                               "out/evaluate-behavior/behavior.json"),
    "variant": Stage(("variant", "--kind", "trimmed", "--dataset", DATASET, "--out", "{out}"),
                     "out/variant/v.h5"),
    "export-d4morl": Stage(("export-d4morl", DATASET, "--out", "{out}"), "out/export-d4morl/d.pkl"),
    "import-d4morl": Stage(("import-d4morl", PICKLE, "--out", "{out}", "--no-progress"),
                           "out/import-d4morl/d.h5"),
    "dataset-stats": Stage(("dataset-stats", "--datasets", DATASET, "--out-dir", "{out}"),
                           "out/dataset-stats", False),
    # A case exports another id into the root of the earlier export (one id is written once).
    "export-minari": Stage(("export-minari", "--dataset", DATASET, "--out", "{out}"),
                           "out/export-minari", False,
                           ("--id", f"d4morl-peda/{SWIMMER}/other-v0")),
    "tables": Stage(("tables", "--eval-dir", "in/eval", "--out-dir", "{out}", *SELECTION),
                    "out/tables", False),
    "plots": Stage(("plots", "--eval-dir", "in/eval", "--out-dir", "{out}", *SELECTION),
                   "out/plots", False),
    "curves": Stage(("curves", "--models-dir", "in/models", "--out-dir", "{out}", "--envs",
                     SWIMMER, "--methods", "bc_p", "--qualities", "expert", "--dists", "uniform",
                     "--n-traj", "4", "--seeds", "0"), "out/curves", False),
    # Its report and plots go into the ensembles' root: a copy of in/behavior.
    "behavior-report": Stage(("behavior-report", "--root", "{out}", "--envs", SWIMMER),
                             "out/behavior-report", False),
    "dvc-yaml": Stage(("dvc-yaml", "--config", "in/config.yaml", "--out", "{out}"),
                      "out/dvc-yaml/dvc.yaml"),
    "check-config": Stage(("check-config", "--config", "in/config.yaml"), None),
    "docs-reference": Stage(("docs-reference", "--out", "{out}"), "out/docs-reference", False),
    # It packs the work directory WORK into WORK.tar.gz: ``{work}`` is the output, less
    # ``.tar.gz``.
    "behavior-pack": Stage(("behavior-pack", "--work-dir", "{work}"),
                           "out/behavior-pack/work.tar.gz"),
    # A toy study: one run of two steps (tests/test_budget.py's at its smallest).
    "budget-study": Stage(("budget-study", "--config", "in/study.yaml", "--out", "{out}"),
                          "out/budget-study", False,
                          log=r"^budget study: \d+ runs stored, \d+ to run$|^\[\d+/\d+\] "),
    # Two weights of 64 PPO steps: the work directory and the ensemble, both under the output.
    "train-behavior": Stage(("train-behavior", "--env", SWIMMER, "--work-dir", "{out}/work",
                             "--out", "{out}/behavior", "--no-progress", *TINY_PPO),
                            "out/train-behavior", False),
    "ood-report": Stage(("ood-report", "--eval-dir", "in/ood-eval", "--front-dir", "in/ood-front",
                         "--out-dir", "{out}",
                         "--envs", SWIMMER, "--methods", "bc_p", "--n-traj", str(OOD_N)),
                        "out/ood-report", False),
}
#: The stages that write files, and those that read a dataset.
WRITERS = [s for s, st in STAGES.items() if st.out is not None]
FILE_WRITERS = [s for s in WRITERS if STAGES[s].file_output]
READERS = ["fit-rtg", "fit-front", "train", "variant", "export-d4morl", "dataset-stats",
           "evaluate-behavior", "export-minari", "ood-report"]
#: The dataset a reader's dataset faults damage, where it is not DATASET (ood-report's
#: bands come from the variant file's record).
DATASET_OF = {"ood-report": OOD_VARIANT}
#: The result file a result fault damages, for each stage that reads metrics.
RESULT_OF = {"tables": "in/eval/bc_p/MO-Swimmer-v2_100_expert_uniform/seed0.json",
             "ood-report": f"in/ood-eval/bc_p/{SWIMMER}_{OOD_N}_expert_uniform_trimmed/seed0.json"}


#: The budget-study stage's config: one bc_p run of two steps on four trajectories.
STUDY = {"out": "out/budget-study", "envs": [SWIMMER], "qualities": ["expert"],
         "methods": ["bc_p"], "archs": {"cpu": {"hidden": 16}}, "ladder": [2], "seeds": [0],
         "plateau_fraction": 0.95, "base_config": "config/smoke.yaml",
         "data": {"n_traj": 4, "dist": "uniform", "seed": 0, "batch_size": 4,
                  "behavior_dir": "in/behavior"},
         "eval": {"divisions_2obj": 2, "divisions_3obj": 2, "episodes": 1,
                  "aggregate": "median", "seed": 0}}


# --- bad values of each key type ------------------------------------------------------------

#: The bad values every key of a type is given (tests/test_fault_values.py, in process), the
#: values out of the key's own range aside: a method config field's (by its type) and a
#: schema key's (its ``minimum``, ``exclusiveMinimum`` and ``maximum``). A list is given a
#: list holding an element of another type than its items'.
BAD_VALUES: dict[str, tuple] = {
    "float": (float("nan"), float("inf"), float("-inf")),
    "int": (1.5, "many"),
    "bool": ("maybe", 2),
    "enum": ("nosuch",),
    "str": (1,),
}
#: In a schema path: any key of a mapping (tests put a real one there).
ANY_KEY = "*"


def type_of(hint, choice: bool = False) -> str:
    """The key type of a method config field's type hint (a ``str`` field is a choice)."""
    return {float: "float", bool: "bool", int: "int", str: "enum" if choice else "str"}[hint]


def set_text(value) -> str:
    """``value`` as ``--set KEY=TEXT`` gives it."""
    return str(value)


def _resolve(schema: dict, node: dict) -> dict:
    while "$ref" in node or ("allOf" in node and len(node["allOf"]) == 1):
        if "$ref" in node:
            ref = node["$ref"].removeprefix("#/").split("/")
            target = schema
            for part in ref:
                target = target[part]
            node = {**{k: v for k, v in node.items() if k != "$ref"}, **target}
        else:
            node = {**{k: v for k, v in node.items() if k != "allOf"}, **node["allOf"][0]}
    return node


def kind_of(node: dict) -> str | None:
    """A resolved schema node's key type, or None for a mapping."""
    if "enum" in node:
        return "enum"
    types = node.get("type")
    types = [t for t in (types if isinstance(types, list) else [types]) if t != "null"]
    return {"number": "float", "integer": "int", "boolean": "bool", "string": "str",
            "array": "list"}.get(types[0] if types else None)


def schema_leaves(schema: dict, node: dict | None = None, path: tuple = ()):
    """(path, resolved node) of every key of a leaf type the schema declares: the keys of
    each object's ``properties``, and (as :data:`ANY_KEY`) the values of a mapping whose
    values are of a leaf type. The free-form mappings of method hyperparameters are the
    method config fields' (swept as such)."""
    node = _resolve(schema, schema if node is None else node)
    if kind_of(node) is not None:
        if "items" in node:
            node = {**node, "items": _resolve(schema, node["items"])}
        yield path, node
        return
    for key, sub in node.get("properties", {}).items():
        yield from schema_leaves(schema, sub, (*path, key))
    extra = node.get("additionalProperties")
    if isinstance(extra, dict) and kind_of(_resolve(schema, extra)) is not None:
        yield from schema_leaves(schema, extra, (*path, ANY_KEY))


def bad_values_of(node: dict) -> list:
    """The bad values of a resolved schema node: its type's, then those out of its range."""
    kind = kind_of(node)
    if kind == "list":
        item = kind_of(node.get("items", {})) or "str"
        return [[1] if item in ("str", "enum") else ["many"]]
    values = list(BAD_VALUES[kind])
    if kind in ("int", "float"):
        if "minimum" in node:
            values.append(node["minimum"] - 1)
        if "exclusiveMinimum" in node:
            values.append(node["exclusiveMinimum"])
        if "maximum" in node:
            values.append(node["maximum"] + 1)
    return values


#: One key of each type through the real command line (the campaign's ``bad-TYPE`` cases):
#: ``train --set KEY=VALUE`` (a bc_p config field) and ``check-config`` on the workspace's
#: config holding the value at that key path.
VALUE_CASES: dict[str, dict[str, tuple]] = {
    "float": {"train": ("dropout", float("-inf")),
              "check-config": (("rtg", "best_fraction"), float("inf"))},
    "int": {"train": ("n_layer", 1.5), "check-config": (("datasets", "n_traj"), 1.5)},
    "int-range": {"train": ("batch_size", 0), "check-config": (("eval", "seed"), -1)},
    "bool": {"train": ("bf16", 2), "check-config": (("train", "resume"), "maybe")},
    "enum": {"train": ("state_norm", "nosuch"),
             "check-config": (("eval", "aggregate"), "nosuch")},
    "list": {"check-config": (("seeds",), ["many"])},
}


def _value_fault(kind: str) -> "Fault":
    cases = VALUE_CASES[kind]
    said = []
    if "train" in cases:
        key, value = cases["train"]
        said.append(f"`train --set {key}={set_text(value)}`")
    if "check-config" in cases:
        path, value = cases["check-config"]
        said.append(f"`{'.'.join(path)}: {_yaml_text(value)}` in the workflow config")
    what = {"float": "a non-finite float", "int": "a fraction for an integer",
            "int-range": "an integer out of its range", "bool": "a word that is no boolean",
            "enum": "an unknown choice", "list": "a list of the wrong element type"}[kind]
    return Fault(f"bad-{kind}", f"{what}: {'; '.join(said)}", tuple(cases), r"{path}",
                 "one line naming the key", KEPT)


def _yaml_text(value) -> str:
    import yaml

    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("\n...")


@dataclass(frozen=True)
class Fault:
    """A fault class: what is done to the workspace or the command, on which stages.

    tests/test_fault_harness.py's ``prepare`` does the damage named by ``key`` to a copy of the
    workspace and gives the command's arguments; ``see`` is a regular expression the
    one line must match (``{path}``: the path the fault is about, ``{out}``: the stage's
    output); ``status`` the exit statuses accepted; ``signal`` a signal sent once the stage
    reaches its first rename (``random``: a seeded one, at a seeded rename); ``needs`` maps
    stages to the branch that delivers them (``*``:
    all of them).
    """

    key: str
    tried: str
    stages: tuple[str, ...]
    see: str
    seen: str           # what the user sees, for docs/faults.md
    kept: str           # what is kept, for docs/faults.md
    status: tuple[int, ...] = (2,)
    signal: str | None = None
    needs: dict = field(default_factory=dict)

    def needs_of(self, stage: str) -> str | None:
        return self.needs.get(stage, self.needs.get("*"))


KEPT = "every file of the workspace: bytes and modification time; nothing added"
OS = "faults_os"
VALUES = "faults_values"
#: The stages whose writers already turn ENOTDIR and EISDIR into one line.
ALREADY = {s: None for s in ("collect", "variant", "export-d4morl", "import-d4morl")}
#: The stages whose writers already turn any OSError into one line.
WRITE_ERRORS = {"*": OS, "variant": None}

FAULTS: list[Fault] = [
    # --- damaged dataset files ---------------------------------------------------------
    Fault("tampered", "one action value of the dataset changed after it was written",
          tuple(READERS), r"content hash mismatch.*{path}|{path}.*content hash mismatch",
          "`NAME.h5: content hash mismatch (...)`", KEPT,
          needs={"evaluate-behavior": VALUES}),
    Fault("tampered-returns", "one return of the dataset changed after it was written (a field "
          "`evaluate-behavior` reads)", ("evaluate-behavior", "fit-rtg"),
          r"{path}.*(content hash mismatch|'returns' does not equal the sum of its raw_rewards)",
          "`NAME.h5: trajectory 1: field 'returns' does not equal the sum of its raw_rewards` "
          "(or `content hash mismatch`)", KEPT, needs={"evaluate-behavior": VALUES}),
    Fault("nan", "NaN in `observations`, the content hash recomputed (another program's file)",
          tuple(READERS), r"{path}.*'observations' is not finite",
          "`NAME.h5: trajectory 0: field 'observations' is not finite at step N`", KEPT,
          needs={"evaluate-behavior": VALUES}),
    Fault("truncated", "the dataset file cut to half its length", tuple(READERS),
          r"corrupt dataset file {path}", "`corrupt dataset file NAME.h5: ...`", KEPT),
    Fault("no-hash", "the `content_hash` removed from the dataset's metadata", tuple(READERS),
          r"{path}.*no content_hash", "`NAME.h5: no content_hash in the file's metadata ...`",
          KEPT, needs={"evaluate-behavior": VALUES}),
    Fault("missing-field", "the `actions` field deleted from the dataset", tuple(READERS),
          r"{path}.*'actions' is missing", "`NAME.h5: field 'actions' is missing`", KEPT,
          needs={"evaluate-behavior": VALUES}),
    Fault("tampered-env", "the environment id of the dataset changed to one that does not "
          "exist (`MO-Foo-v2`)", tuple(READERS), r"{path}|MO-Foo-v2",
          "one line naming the dataset or the unknown id", KEPT,
          needs={"*": VALUES, "train": None, "evaluate-behavior": None, "export-minari": None}),
    Fault("tampered-quality", "the quality in the dataset's metadata changed (`expert` to "
          "`amateur`)", tuple(READERS), r"{path}",
          "one line naming the dataset", KEPT,
          needs={"*": VALUES, "evaluate-behavior": None}),
    # --- bad values ----------------------------------------------------------------------
    Fault("lr-nan", "`train --set lr=nan`",
          ("train",), r"\blr\b", "one line naming `lr`", KEPT, needs={"*": VALUES}),
    Fault("lr-inf", "`train --set lr=inf`", ("train",), r"\blr\b", "one line naming `lr`", KEPT,
          needs={"*": VALUES}),
    Fault("lr-huge", "`train --set lr=1e9`", ("train",), r"\blr\b", "one line naming `lr`",
          KEPT, needs={"*": VALUES}),
    Fault("weight-decay-nan", "`train --set weight_decay=nan`", ("train",), r"weight_decay",
          "one line naming `weight_decay`", KEPT, needs={"*": VALUES}),
    Fault("config-lr-nan", "`lr: .nan` for `bc_p` in the workflow config", ("check-config",
          "dvc-yaml"), r"lr", "one line naming `method_params.bc_p.lr` and the config", KEPT,
          needs={"*": VALUES}),
    Fault("config-episodes-0", "`eval.episodes: 0` in the workflow config",
          ("check-config", "dvc-yaml"), r"eval\.episodes", "one line naming `eval.episodes`",
          KEPT),
    *(_value_fault(kind) for kind in VALUE_CASES),
    Fault("study-ladder-nan", "`ladder: [.nan]` in a budget study's config", ("budget-study",),
          r"{path}.*ladder", "one line naming the config and `ladder[0]`", KEPT),
    Fault("gamma-nan", "`train-behavior --gamma nan`", ("train-behavior",),
          r"--gamma must be in \(0, 1\], got nan", "`--gamma must be in (0, 1], got nan`",
          KEPT),
    Fault("rtg-nan", "a NaN coefficient in the RTG regressor JSON", ("train", "evaluate"),
          r"{path}: coefficients are not finite", "`rtg.json: coefficients are not finite`",
          KEPT),
    Fault("n-traj-0", "`collect --n-traj 0`", ("collect",), r"n_traj must be a positive integer",
          "`n_traj must be a positive integer`", KEPT),
    Fault("n-traj-huge", "`collect --n-traj 1000000000`", ("collect",),
          r"(?i)(memory|[GMT]i?B)", "one line with the memory it would take", KEPT,
          needs={"*": OS}),
    Fault("divisions-0", "`evaluate --divisions 0`", ("evaluate", "evaluate-behavior"),
          r"empty preference lattice", "`empty preference lattice`", KEPT),
    Fault("divisions-huge", "`--divisions 100000000`", ("evaluate", "evaluate-behavior"),
          r"(?i)(memory|[GMT]i?B)", "one line with the memory it would take", KEPT,
          needs={"*": OS}),
    # `plots` draws the arrays, not the metrics: a tampered metric is the tables' to refuse.
    Fault("result-nan", "a NaN hypervolume in a result file", tuple(RESULT_OF), r"{path}",
          "one line naming the result file", KEPT, needs={"*": VALUES}),
    Fault("result-negative", "a negative hypervolume in a result file", tuple(RESULT_OF),
          r"{path}", "one line naming the result file", KEPT, needs={"*": VALUES}),
    Fault("pickle-shared", "a pickle that references one trajectory 400 times",
          ("import-d4morl",), r"{path}", "one line naming the pickle and the bound", KEPT,
          needs={"*": VALUES}),
    Fault("pickle-global", "a pickle whose trajectory calls `os.system` when unpickled",
          ("import-d4morl",), r"refusing to unpickle global 'posix\.system'",
          "`refusing to unpickle global 'posix.system' ...`",
          KEPT + "; the command did not run"),
    # --- the operating system's errors on the write path -----------------------------------
    Fault("ENOSPC", "no space left on the device (injected: every write under the output "
          "directory fails with ENOSPC)", tuple(WRITERS), r"{out}", "one line naming the "
          "output", KEPT, status=(1, 2), needs=WRITE_ERRORS),
    Fault("EROFS", "a read-only file system (injected)", tuple(WRITERS), r"{out}",
          "one line naming the output", KEPT, status=(1, 2), needs=WRITE_ERRORS),
    Fault("EACCES", "a directory the user may not write (injected)", tuple(WRITERS), r"{out}",
          "one line naming the output", KEPT, status=(1, 2), needs=WRITE_ERRORS),
    Fault("EMFILE", "too many open files (injected on the output directory)", tuple(WRITERS),
          r"{out}", "one line naming the output", KEPT, status=(1, 2), needs=WRITE_ERRORS),
    Fault("EFBIG", "the file size limit (`RLIMIT_FSIZE` 0, SIGXFSZ ignored): every write, "
          "Python's and HDF5's, fails with EFBIG", tuple(WRITERS), r"{out}",
          "one line naming the output, no native crash", KEPT, status=(1, 2), needs={"*": OS}),
    Fault("hdf5-close", "the disk fills between the writer's room check and HDF5's flush or "
          "close of the file (injected: the first flush or close of an HDF5 file being "
          "written meets the file size limit at the file's size, inside HDF5)",
          ("collect", "variant", "import-d4morl", "export-minari"), r"{out}",
          "one line naming the output, no native crash", KEPT),
    Fault("ENOTDIR", "the output path under a plain file", tuple(WRITERS), r"out/plain\b",
          "one line naming the output or the plain file in its way", KEPT,
          needs={"*": OS, **ALREADY}),
    Fault("EISDIR", "a directory as the output file", tuple(FILE_WRITERS), r"{out}",
          "one line naming the output", KEPT, needs={"*": OS, **ALREADY}),
    # --- an output onto an input --------------------------------------------------------
    Fault("out-is-input", "the output path is one of the stage's inputs", (
        "collect", "fit-rtg", "train", "evaluate", "evaluate-behavior", "variant",
        "export-d4morl", "import-d4morl", "dvc-yaml", "budget-study"), r"{path}",
        "one line naming the input, before any work", KEPT, needs={"*": OS}),
    Fault("minari-dotdot", "`export-minari --id ../../escape-v0`", ("export-minari",),
          r"escape", "one line naming the id", KEPT + "; no directory created",
          needs={"*": OS}),
    # --- signals ------------------------------------------------------------------------
    Fault("SIGTERM", "SIGTERM when the stage reaches its first rename (its temporary file is "
          "whole, the output not yet replaced)", tuple(WRITERS),
          r"interrupted by SIGTERM; stopped before finishing, temporary files removed",
          "`peda STAGE: interrupted by SIGTERM; stopped before finishing, ...` last", KEPT,
          status=(143,), signal="SIGTERM"),
    Fault("SIGHUP", "SIGHUP (a dropped ssh connection) at the same point", tuple(WRITERS),
          r"interrupted by SIGHUP", "`peda STAGE: interrupted by SIGHUP; ...` last", KEPT,
          status=(129,), signal="SIGHUP", needs={"*": OS}),
    Fault("signal-random", "SIGTERM or SIGHUP at a seeded random rename of the run onto the "
          "earlier output (`random.Random(f\"{stage}-1\")` picks one of the renames the "
          "uninterrupted run makes, and the signal)", tuple(WRITERS),
          r"interrupted by SIG(TERM|HUP)",
          "`peda STAGE: interrupted by SIGTERM; ...` (or `SIGHUP`) last", "each file the "
          "interrupted run renamed into place: the uninterrupted run's (JSON less its times); "
          "every other file: bytes and modification time; no temporary file",
          status=(143, 129), signal="random"),
    Fault("SIGTERM-twice", "SIGTERM at the same point, and a second SIGTERM while the stage "
          "removes its temporary file", tuple(WRITERS), r"interrupted by SIGTERM",
          "`peda STAGE: interrupted by SIGTERM; ...` last", KEPT, status=(143,),
          signal="SIGTERM-twice", needs={"*": OS}),
]

CASES = [(f, s) for f in FAULTS for s in f.stages]


def case_id(fault: Fault, stage: str) -> str:
    return f"{fault.key}-{stage}"


# --- faults checked by a test of their own ------------------------------------------------

@dataclass(frozen=True)
class Section:
    """A section of docs/faults.md: its title, a short introduction, and text after its table."""

    title: str
    intro: str
    after: str = ""


@dataclass(frozen=True)
class Checked:
    """A fault checked by tests of its own (in process, or at a point of the run the campaign
    does not reach): its row in ``section``, and the pytest node ids that run it."""

    section: Section
    tried: str
    seen: str
    kept: str
    tests: tuple[str, ...]
    #: Said after the test's name (``slow``, ``one case per stage``).
    note: str = ""


DATASETS = Section(
    "Datasets",
    "What the dataset readers and writers do with a file changed after it was written, one of "
    "an unknown hash format, one that another program wrote, and what makes the same dataset "
    "the same bytes. Every stage that reads a dataset reads it through the one verified reader "
    "(the campaign's dataset cases above); these tests call the readers and writers themselves.",
    "The hash check costs little: on a 200-trajectory Hopper dataset (76,626 steps, 5.0 MB)\n"
    "`load` takes tens of milliseconds of CPU, a tenth of it the hash; `dataset-stats` reads the\n"
    "whole file to check it. `benchmarks/dataset_load.py` measures it\n"
    "([benchmarks.md](benchmarks.md#loading-a-dataset)).")
PICKLES = Section(
    "Original D4MORL pickles",
    "The authors' pickles are read by a restricted unpickler (only numpy arrays and plain "
    "Python values) and checked for their layout before anything is written.")
COMMANDS = Section(
    "Stages and commands",
    "Signals at other points than the campaign's, `kill -9`, and the bad arguments, modules "
    "and files each stage's own tests try.")
WORKFLOW = Section(
    "The workflow",
    "Snakemake around the stages: a killed workflow, a lock left behind, inputs touched.")
VALUES = Section(
    "Bad values of every key",
    "Every key a user can set is given the bad values of its type and the values out of its "
    "range, in process (`peda.cli.main`); the campaign's `bad-*` cases above give one key "
    "of each type through the real command line.")
SECTIONS = [VALUES, DATASETS, PICKLES, COMMANDS, WORKFLOW]


def _values_text(kinds, text=None) -> str:
    """The bad values of ``kinds`` as a user writes them (``text``: YAML's spelling)."""
    text = text or _yaml_text
    return "; ".join(f"{k}: " + ", ".join(f"`{text(v)}`" for v in BAD_VALUES[k])
                     for k in kinds)

CHECKED: list[Checked] = [
    # --- Bad values of every key
    Checked(VALUES,
        "every field of every method config class (one registered method per class) as `peda "
        "train --set KEY=VALUE`: " + _values_text(("float", "int", "bool", "enum"), set_text)
        + "; and "
        "`-1` for every float (a logarithm aside), `0` and `-1` for every integer (`0` only "
        "where it does not mean off)",
        "`peda train: error: config KEY must be ...` or `... config key 'KEY': cannot read "
        "'VALUE' as int`, one line naming the key, exit 2, before any step",
        "no output directory",
        ("tests/test_fault_values.py::test_a_bad_method_config_value_is_one_line_naming_the_key",
         "tests/test_fault_values.py::test_every_config_class_and_type_is_swept"),
        note="one case per field and value"),
    Checked(VALUES,
        "every key `workflow/schemas/config.schema.yaml` declares (a mapping's value at a "
        "real key), as `peda check-config` on `config/smoke.yaml` holding the value: "
        + _values_text(("float", "int", "bool", "enum", "str")) + "; a list holding an "
        "element of another type; and the values just outside the key's `minimum`, "
        "`exclusiveMinimum` and `maximum`",
        "`peda check-config: error: CONFIG: config key KEY: ...`, one line naming the config "
        "and the key, exit 2",
        "nothing runs",
        ("tests/test_fault_values.py::test_a_bad_workflow_config_value_is_one_line_naming_the_key",
         "tests/test_fault_values.py::test_every_schema_key_type_is_swept"),
        note="one case per key and value"),
    Checked(VALUES,
        "the same for every key of `workflow/schemas/budget.schema.yaml`, as `peda "
        "budget-study` on a one-run study holding the value",
        "`peda budget-study: error: STUDY: config key KEY: ...`, one line naming the study "
        "config and the key, exit 2 (a NaN `plateau_fraction`, which a schema's range "
        "accepts, too)",
        "no output directory",
        ("tests/test_fault_values.py::test_a_bad_budget_study_value_is_one_line_naming_the_key",),
        note="one case per key and value"),
    # --- Datasets
    Checked(DATASETS,
        "one action value of a dataset changed after it was written (h5py edit), read in process",
        "`load` and `verify_file` (streamed in pieces of 7 rows): `content hash mismatch`, one "
        "line naming the file",
        "",
        ("tests/test_faults.py::test_load_refuses_a_file_changed_after_it_was_written",)),
    Checked(DATASETS,
        "`save` of a dataset whose metadata carries a stale `content_hash`",
        "the file records the hash of the arrays written (`load` and `verify_file` agree)",
        "",
        ("tests/test_faults.py::test_save_records_the_hash_of_what_it_writes",)),
    Checked(DATASETS,
        "`save` (of a dataset or a variant) next to a `.NAME.PID.tmp` that a killed writer left",
        "the leftover of a process that no longer runs is deleted, a running writer's file is "
        "left alone, the dataset is written",
        "the other files in the folder",
        ("tests/test_faults.py::test_save_clears_a_killed_writers_temporary_file_and_keeps_a_live_ones",)),
    Checked(DATASETS,
        'the `content_hash_version` next to the hash changed to `2`, `0` or `"1"` (a hash made '
        "by another definition)",
        "`load`, `verify_file` and `peda fit-rtg`: one line, `NAME.h5: content hash format "
        "version 2 is not one this peda knows (it reads version 1); re-create the file with "
        "this peda, or read it with the peda that wrote it`, exit 2, before the hash is "
        "compared; a file without the entry (written before it was recorded) loads as version "
        "1, the same definition",
        "no RTG file",
        ("tests/test_d4morl_io.py::test_an_unknown_content_hash_version_is_refused_in_one_line",
         "tests/test_d4morl_io.py::test_both_writers_record_the_content_hash_version")),
    Checked(DATASETS,
        "NaN in `returns` (hash matching) read by `peda evaluate-behavior`, which reads only "
        "returns and preferences",
        "`peda evaluate-behavior: error: NAME.h5: field 'returns' is not finite (row 2)`, exit "
        "2, one line",
        "a result written before is unchanged (bytes and mtime); run to a fresh path, no result "
        "file",
        ("tests/test_faults.py::test_evaluate_behavior_refuses_non_finite_returns_and_writes_nothing",)),
    Checked(DATASETS,
        "the same NaN read with the partial reader alone (`read_fields(path, ('returns', "
        "'preferences'))`)",
        "`DatasetError`: `field 'returns' is not finite`",
        "",
        ("tests/test_faults.py::test_partial_readers_refuse_non_finite_fields",)),
    Checked(DATASETS,
        "NaN in a dataset handed to the trainer in memory",
        "`trajectory 0: field 'observations' is not finite`",
        "no model",
        ("tests/test_train.py::test_bad_inputs_are_clear_errors",)),
    Checked(DATASETS,
        "`evaluate-behavior --dataset` of another environment / quality than `--env` / "
        "`--quality`",
        "`peda evaluate-behavior: error: dataset NAME.h5 is for MO-Swimmer-v2, not "
        "MO-Hopper-v2` / `... is expert data, not amateur`, exit 2 (a file that records no "
        "quality is not checked for it)",
        "the previous result unchanged (bytes and mtime)",
        ("tests/test_faults.py::test_evaluate_behavior_refuses_a_dataset_of_another_env_or_quality",)),
    Checked(DATASETS,
        "the same variant built twice, a second apart (`peda variant`, same input); the same "
        "dataset written twice with `save`",
        "identical bytes: no time or host inside the file (its provenance has the command, code "
        "version and input hash)",
        "the new file",
        ("tests/test_variants.py::test_the_same_variant_built_twice_a_second_apart_has_the_same_bytes",)),
    Checked(DATASETS,
        "the same dataset exported to Minari twice, a second apart",
        "identical bytes, file for file (`main_data.hdf5`, `metadata.json`)",
        "",
        ("tests/test_minari.py::test_the_same_export_a_second_later_has_the_same_bytes",)),
    Checked(DATASETS,
        "the `content_hash_version` in a Minari export's `metadata.json` changed to `2`, `0` or "
        '`"1"`',
        "`peda.minari_export.to_dataset`: one line, "
        "`ROOT/d4morl/ENV/NAME-v0/data/metadata.json: content hash format version 2 is not one "
        "this peda knows (it reads version 1); ...`, before the hash is compared; the export "
        "records version 1, and one without the entry (made before it was recorded) loads as "
        "version 1",
        "",
        ("tests/test_minari.py::test_an_export_of_an_unknown_content_hash_version_is_refused_in_one_line",)),
    Checked(DATASETS,
        "the same dataset collected twice (same config, same code)",
        "identical bytes: no time or host inside the file (the log has them: `collected in 0.4 "
        "s on HOST at TIME`), so Snakemake's checksum and DVC's hash see no change and nothing "
        "downstream reruns",
        "the new file",
        ("tests/test_faults.py::test_recollection_gives_identical_bytes",)),
    # --- Original D4MORL pickles
    Checked(PICKLES,
        "a pickle of another global: an arbitrary class (`io.BytesIO`), `builtins.eval`, Python "
        "2's `__builtin__.getattr`, a numpy random generator",
        "`refusing to unpickle global ...` (read in process)",
        "",
        ("tests/test_d4morl_io.py::test_other_globals_are_refused",)),
    Checked(PICKLES,
        "a dict instead of a list, an empty list, a missing key, observations of the wrong "
        "shape, an object-dtype array, a preference that changes within a trajectory, "
        "`terminals` True before the last row",
        "`D4MORLFormatError` naming it (`expected a list`, `no trajectories`, `trajectory 0: "
        "missing key`, `trajectory 0: 'observations' has shape (4, 7), expected (4, 11)`, `... "
        "has dtype object`, `not the same on every row`, `True before the last row`)",
        "no output file",
        ("tests/test_d4morl_io.py::test_object_arrays_and_bad_layouts_are_format_errors",)),
    Checked(PICKLES,
        "a `timeouts` key of the wrong length",
        "`trajectory 1: 'timeouts' must have shape ...`",
        "no output file",
        ("tests/test_d4morl_io.py::test_bad_timeouts_key_is_a_format_error",)),
    Checked(PICKLES,
        "a pickle cut in half",
        "`corrupt pickle ...` (read in process)",
        "",
        ("tests/test_d4morl_io.py::test_truncated_pickle_is_a_clear_error",)),
    Checked(PICKLES,
        "the same pickle imported twice, a second apart (`peda import-d4morl`)",
        "identical bytes: no time or host inside the file",
        "the new file",
        ("tests/test_d4morl_io.py::test_the_same_pickle_imported_a_second_later_has_the_same_bytes",)),
    Checked(PICKLES,
        "a file name that is not `ENV_N_QUALITY_DIST.pkl`; `--env` of an environment the shapes "
        "do not fit",
        "`peda import-d4morl`: `cannot parse env/quality/distribution from the file name ... "
        "pass --env`, exit 2 (with `--env MO-Hopper-v2` it imports); `--env MO-Ant-v2`: `... "
        "expected (5, 27)`, exit 2",
        "",
        ("tests/test_d4morl_io.py::test_file_name_parsing_and_env_override",)),
    Checked(PICKLES,
        "an exported pickle opened with numpy 1.23 (the authors' environment)",
        "it loads: the export names only `numpy.ndarray` and `numpy.dtype`, never `numpy._core` "
        "(checked by hand with numpy 1.23.5 as well)",
        "",
        ("tests/test_d4morl_io.py::test_export_loads_under_numpy_1_and_2",)),
    Checked(PICKLES,
        "a trajectory that really terminated on step 500, exported and imported again",
        "still a termination: the export adds the recorded `timeouts` and the import uses them "
        '(the length rule only for the authors\' own files, said so in `meta["terminal_rule"]`)',
        "",
        ("tests/test_d4morl_io.py::test_a_termination_at_step_500_survives_the_round_trip",)),
    # --- Stages and commands
    Checked(COMMANDS,
        "SIGTERM (how Snakemake, DVC and `scancel` stop a job) or SIGINT (Ctrl-C) while `peda "
        "collect` writes its temporary dataset file",
        "exactly one stderr line, `peda collect: interrupted by SIGTERM; stopped before "
        "finishing, temporary files removed` (`SIGINT` for Ctrl-C), exit 143 (130 for SIGINT)",
        "the output directory is empty: no dataset file, no temporary file",
        ("tests/test_faults.py::test_a_signal_ends_collect_in_one_line_and_leaves_no_file",)),
    Checked(COMMANDS,
        "SIGTERM once `peda collect` has created its temporary dataset file (on a loaded "
        "machine the signal can land after the last write; the stage then ends as the next row "
        "says, and the test tries again, at most three times; the same for the next two rows)",
        "the same line last on stderr, no traceback, exit 143",
        "the output directory is empty; the same command again writes the uninterrupted run's "
        "bytes",
        ("tests/test_kill.py::test_sigterm_mid_collection",)),
    Checked(COMMANDS,
        "SIGTERM during `peda train`, once its first checkpoint is on disk",
        "the same line (`peda train: ...`) last on stderr, no traceback, exit 143",
        "no `policy.json`, no `model.safetensors`, no temporary file; the checkpoint loads and "
        "is mid-run; the same command resumes to the uninterrupted run's weights, log and "
        "`policy.json` (JSON and CSV less creation and training times)",
        ("tests/test_kill.py::test_sigterm_mid_training",)),
    Checked(COMMANDS,
        "SIGTERM during `peda evaluate`, once its progress bar is up (rollouts running)",
        "the same line (`peda evaluate: ...`) last on stderr, on a line of its own (the bar is "
        "closed first; a signal landing inside the bar's own drawing, seen on a loaded machine, "
        "leaves the line after the bar's text), no traceback, exit 143",
        "no result file, no temporary file; the same command writes the uninterrupted result",
        ("tests/test_kill.py::test_sigterm_mid_evaluation",)),
    Checked(COMMANDS,
        "a signal whose exception Python swallows (raised inside a weakref callback, as a "
        "SIGTERM arriving while the stage's objects are freed is; seen on a loaded machine)",
        "the stage runs to its end; `peda STAGE: interrupted by SIGTERM as it finished; its "
        'outputs are complete` last on stderr (after Python\'s own "Exception ignored" report), '
        "exit 143: the signal is never lost",
        "the stage's outputs, complete",
        ("tests/test_faults.py::test_a_signal_python_swallows_still_ends_the_stage_with_its_status",)),
    Checked(COMMANDS,
        "SIGTERM while a stage's progress bar is open (not closed by the stage on the way out)",
        "the bar is closed first, so the interrupted line is a line of its own",
        "",
        ("tests/test_faults.py::test_an_interrupt_ends_the_progress_bar_line_before_its_message",)),
    Checked(COMMANDS,
        "SIGTERM during `peda fit-rtg`, `variant`, `evaluate-behavior`, `dataset-stats`, "
        "`export-d4morl`, `import-d4morl`, `tables` or `plots`, at one of the renames the "
        'uninterrupted run makes (picked with `random.Random(f"{stage}-0")`): the temporary '
        "file is whole on disk, the final file not yet there. At toy size these stages end in "
        "under a second, so the test runs the real command (`peda.cli.main`) with `os.replace` "
        "of a `.tmp` file made to wait at that rename for the signal",
        "the same line (`peda STAGE: ...`) last on stderr, no traceback, exit 143",
        "no temporary file; the file of the interrupted rename is not there; the files renamed "
        "before it are whole (equal to the uninterrupted run's); the same command again, "
        "uninstrumented, gives the uninterrupted run's files (JSON less its creation time; the "
        "datasets of `variant` and `import-d4morl` byte for byte)",
        ("tests/test_sigterm.py::test_sigterm_at_a_seeded_rename_leaves_no_partial_output",),
        note="one case per stage"),
    Checked(COMMANDS,
        "SIGTERM during `peda train-behavior` (resuming a run of 128 steps per weight to 256), "
        "`behavior-report`, `dvc-yaml` (`config/config.yaml`: three files), `budget-study` (a "
        "stored study, one more seed to train), `export-minari` (another id into a root that "
        "holds an export of the same namespace) or `ood-report`, each run onto a previous good "
        "output, at one of the renames the uninterrupted run onto that output makes (picked the "
        "same way): the same instrumented `os.replace` as above, which also waits for a "
        "directory built inside a `.tmp` one (the Minari export's); `check-config`, which "
        "writes nothing, paused once it has validated the config and counts the jobs",
        "the same line (`peda STAGE: ...`) last on stderr, no traceback, exit 143; "
        "`check-config` prints nothing on stdout",
        "each file of the previous output the interrupted run had not yet renamed into place: "
        "bytes and modification time unchanged; each file it had renamed: the uninterrupted "
        "run's (JSON less creation and wall-clock times, `budget-study`'s less its training "
        "CPU-seconds); no other file, no temporary file or directory (nothing new in `TMPDIR` "
        "either); `check-config`: the directory it ran in unchanged. The same command again "
        "gives the uninterrupted run's files (`train-behavior`: every weight trained to 256 "
        "steps and an ensemble that loads; PPO resumed from the interrupted run's checkpoints "
        "need not retrace the same floats)",
        ("tests/test_sigterm.py::test_sigterm_onto_a_previous_output_keeps_it",),
        note="one case per stage"),
    Checked(COMMANDS,
        "SIGTERM to `peda budget-study --jobs 2` while both its workers train a run",
        "the same line (`peda budget-study: ...`) last on stderr, no traceback, exit 143",
        "the workers stop with it (they do not finish their runs or start the queued ones); "
        "no run's temporary directory, no new record in `runs.jsonl`",
        ("tests/test_budget.py::test_a_stopped_study_stops_its_workers",)),
    Checked(COMMANDS,
        "an exception or KeyboardInterrupt inside a collection",
        "the error's one line",
        "no dataset file, no temporary file",
        ("tests/test_collect.py::test_interrupted_collection_leaves_no_file",)),
    Checked(COMMANDS,
        "`kill -9` of `peda collect`, `peda train` (checkpointing every step) or `peda "
        "evaluate` at seeded random moments after the stage has begun its work (its temporary "
        "dataset file, first checkpoint, progress bar) up to just after its final rename, then "
        "the same command again",
        "no line (the process cannot react)",
        "the killed run leaves no final file unless it is whole (a dataset, a `policy.json` "
        "with its weights, a result JSON with its arrays equal to an uninterrupted run's), and "
        "a checkpoint that loads; it may leave a hidden `.NAME.PID....tmp`: the next run "
        "writing NAME deletes those of processes that no longer run. The rerun (training "
        "resumes from `OUT/checkpoint/`) gives the uninterrupted run's bytes (JSON: all but the "
        "creation and training time) and no temporary file",
        ("tests/test_kill.py::test_kill_9_then_the_same_command_gives_the_uninterrupted_result",)),
    Checked(COMMANDS,
        "`kill -9` the moment a training checkpoint's temporary file appears",
        "",
        "the previous whole checkpoint; the rerun ends with the uninterrupted run's files",
        ("tests/test_kill.py::test_kill_9_while_a_checkpoint_is_written",)),
    Checked(COMMANDS,
        "a dead writer's temporary files next to a dataset or a result",
        "",
        "deleted by the next `collect` / `evaluate` writing that file; one of a live process is "
        "left alone",
        ("tests/test_kill.py::test_a_dead_writers_temporary_file_is_removed_by_the_next_run",)),
    Checked(COMMANDS,
        "training stopped cooperatively at step 12 (in process), then resumed",
        "",
        "the uninterrupted run's weights and log",
        ("tests/test_train.py::test_interrupted_and_resumed_training_equals_uninterrupted",)),
    Checked(COMMANDS,
        "`collect` with an unknown env (`MO-Foo-v0`), quality (`novice`) or distribution "
        "(`flat`), `--n-traj 0`, `--batch-size -1`",
        "one line naming the value (`MO-Foo-v0`, `argument --quality: invalid choice: "
        "'novice'`, `n_traj must be a positive integer`, `batch_size must be a positive "
        "integer`), exit 2",
        "an earlier `x.h5` at `--out` unchanged (bytes and mtime), no temporary file",
        ("tests/test_collect.py::test_collect_cli_rejects_bad_arguments",)),
    Checked(COMMANDS,
        "`collect` with a `--behavior-dir` that holds no ensemble; an `--out` under a plain file",
        "one line: `behaviour ensemble file missing: .../ensemble.json`; `cannot write output "
        "...`, exit 2",
        "no `x.h5`; the plain file unchanged, nothing else in the directory",
        ("tests/test_collect.py::test_collect_cli_missing_ensemble_and_unwritable_output",)),
    Checked(COMMANDS,
        "`train-behavior --weights nan,0.5` (or `0.7,0.2`, `a,b`, `1.5,-0.5`, `inf,-inf`)",
        "`peda train-behavior: error: bad weight 'nan,0.5': entries must be finite, >= 0 and "
        "sum to 1`",
        "no work directory, no output directory",
        ("tests/test_behavior.py::test_train_behavior_cli_rejects_bad_weights",)),
    Checked(COMMANDS,
        "`train-behavior --steps-per-weight -5`, `--n-envs 0`, `--gamma nan`, `--learning-rate "
        "inf`, `--seed -1`, three weights for a two-objective env, `--run nosuch`",
        "`--steps-per-weight must be a positive integer, got -5` (one line naming the flag)",
        "no work directory",
        ("tests/test_behavior.py::test_train_behavior_cli_checks_flags_before_any_work",)),
    Checked(COMMANDS,
        "`peda train` with an unknown method, an unknown `--set` key, a missing dataset or RTG "
        "file, run into a finished model's `--out`",
        "`unknown method 'nope'; known methods: ...`, `unknown config key 'batchsize'`, "
        "`dataset file not found: ...` (one line, exit 2)",
        "every file of that `--out` unchanged (bytes and mtime)",
        ("tests/test_train.py::test_cli_train_end_to_end_and_one_line_errors",)),
    Checked(COMMANDS,
        "training in process with an unknown method or config key, an RTG regressor of another "
        "env, a dataset whose shapes do not match its env, non-finite observations",
        "`ValueError`: `unknown method 'dt'`, `unknown config key 'stepz'`, `RTG regressor is "
        "for MO-Ant-v2`, `dataset says env MO-HalfCheetah-v2 but has obs_dim 11`, `trajectory "
        "0: field 'observations' is not finite`, before any step",
        "",
        ("tests/test_train.py::test_bad_inputs_are_clear_errors",)),
    Checked(COMMANDS,
        "a method module with a syntax error and one importing a missing module, next to the "
        "shipped methods",
        "one warning line per broken file, `peda: warning: method module skipped: "
        ".../zz_syntax.py, line 1: SyntaxError: invalid syntax` (`... zz_import.py, line 1: "
        "ModuleNotFoundError: No module named ...`); `modt_p`, `morvs_p`, `bc_p`, `cql_p` still "
        "registered; asking for a method of a broken file: `ValueError` naming both files",
        "",
        ("tests/test_faults.py::test_a_broken_method_module_is_one_line_and_the_others_still_work",)),
    Checked(COMMANDS,
        "`peda train` with those broken modules present",
        "`bc_p` trains (`policy.json` written); `--method zz`: one line, `unknown method 'zz'; "
        "known methods: ...; not importable: .../zz_syntax.py, line 1: SyntaxError: ...`, exit 2",
        "",
        ("tests/test_faults.py::test_train_still_runs_with_a_broken_method_module",)),
    Checked(COMMANDS,
        "a syntax error appended to `methods/cql.py` of a copy of the package",
        "one warning line, `peda: warning: method module skipped: .../methods/cql.py, line N: "
        "SyntaxError: ...`; `bc_p` still resolves",
        "",
        ("tests/test_faults.py::test_a_syntax_error_in_a_package_method_file_names_it",)),
    Checked(COMMANDS,
        "a syntax error, or an import of a missing module, in `peda/metrics.py` (imported once "
        "`evaluate-behavior` runs)",
        "`peda evaluate-behavior: error: cannot import .../peda/metrics.py, line N: "
        "SyntaxError: ...` / `... cannot import MODULE (via .../peda/metrics.py, line N): "
        "ModuleNotFoundError: No module named 'MODULE'`, exit 1 (broken code, not bad input)",
        "the previous result unchanged (bytes and mtime)",
        ("tests/test_faults.py::test_an_import_error_in_peda_while_a_stage_runs",)),
    Checked(COMMANDS,
        "`tables --methods nope` (neither registered nor with results under `results/eval/nope`)",
        "`peda tables: error: unknown method 'nope': not a registered method and no results "
        "under results/eval/nope` (the same for `plots`, not tested)",
        "the tables of an earlier run in `--out-dir` unchanged (bytes and mtime)",
        ("tests/test_tables.py::test_missing_seeds_are_named_truthfully",)),
    Checked(COMMANDS,
        "`peda tables` with a seed or a cell missing",
        "exit 0 and the tables: each missing cell reads `missing` with a note naming the "
        "expected file; captions name only the seeds really found (`over seeds 0, 1 (no results "
        "for seed 2)`); one stderr line `peda tables: warning: 8 of 26 result files missing, "
        "shown as notes (first: ...)`",
        "the tables",
        ("tests/test_tables.py::test_missing_seeds_are_named_truthfully",)),
    Checked(COMMANDS,
        "`peda tables` on an empty results directory",
        "`no evaluation results under ...`, exit 2",
        "the tables of an earlier run in `--out-dir` unchanged (bytes and mtime)",
        ("tests/test_tables.py::test_cli_tables",)),
    Checked(COMMANDS,
        "the tables built in process from an empty results directory, an unknown or "
        "unregistered method, `behavior` as a method, an unknown distribution, a result file of "
        "another env under this dataset's name",
        "`no evaluation results under ...`, `unknown method 'nope': not a registered method "
        "...`, `'behavior' is the B column ...`, `unknown preference distribution 'flat'`, `... "
        "holds a result for MO-Swimmer-v2, expected MO-Hopper-v2`",
        "",
        ("tests/test_tables.py::test_bad_selection_and_inconsistent_results",)),
    Checked(COMMANDS,
        "`peda evaluate` with an RTG of another env, a missing policy, `--divisions 0`, run "
        "onto an earlier result",
        "one line naming the problem (`empty preference lattice` for `--divisions 0`), exit 2",
        "the earlier result's JSON and npz unchanged (bytes and mtime), no temporary file",
        ("tests/test_evaluate.py::test_cli_evaluate_with_recorded_rtg",)),
    Checked(COMMANDS,
        "a policy evaluated on another env (in process)",
        "`EvaluationError`: `trained on MO-Hopper-v2, not on the requested MO-Swimmer-v2`",
        "",
        ("tests/test_evaluate.py::test_policy_of_another_environment_is_refused",)),
    Checked(COMMANDS,
        "an empty preference lattice, targets of the wrong shape (in process)",
        "`EvaluationError`: `empty preference lattice`, `targets must have the shape ...`",
        "",
        ("tests/test_evaluate.py::test_bad_lattice_and_shapes",)),
    Checked(COMMANDS,
        "a policy that returns NaN actions",
        "`EvaluationError`: `non-finite actions at step 0`",
        "",
        ("tests/test_evaluate.py::test_non_finite_actions_are_reported",)),
    Checked(COMMANDS,
        "a missing or corrupt result file read back",
        "`FileNotFoundError`: `evaluation result not found: .../seed0.json`; `EvaluationError`: "
        "`corrupt evaluation result ...`",
        "",
        ("tests/test_evaluate.py::test_missing_and_corrupt_results",)),
    Checked(COMMANDS,
        "corrupt RTG regressor JSON, a coefficient of the wrong shape (read in process)",
        "`not valid JSON`, `'coef' has shape ...`",
        "",
        ("tests/test_rtg.py::test_json_round_trip_and_validation",)),
    Checked(COMMANDS,
        "a bad workflow config (25 cases): an unknown key, `eval.episodes: 0`, an unknown env / "
        "distribution / device, a method that is not registered, `methods: [behavior]`, a bad "
        "or misspelt method hyperparameter at each config layer, an entry for all methods "
        "(`method_params.default`), `method_quality_params` or an entry of a 1-dim RTG twin, "
        "retraining into the shipped ensembles, ...",
        "one line naming the key and the config file (`unknown config key seed`, "
        "`eval.episodes`, `'nosuch' is not a registered method`, "
        "`method_env_params.bc_p.MO-Swimmer-v2.amateur.steps (bc_p on MO-Swimmer-v2, amateur "
        "data)`, `method_params.default is not accepted: set the values in each method's entry, "
        "method_params.METHOD`, ...), before any job is planned",
        "nothing runs",
        ("tests/test_workflow.py::test_bad_config_is_one_line_naming_the_key",)),
    Checked(COMMANDS,
        "`peda check-config` on a config with a misspelt key, on a missing file",
        "one line naming `eval.divisons_2obj`, exit 2; `... not found`, exit 2",
        "",
        ("tests/test_workflow.py::test_check_config_cli",)),
    # --- The workflow
    Checked(WORKFLOW,
        "Snakemake itself and its job killed (`kill -9` of the process group, as a lost login "
        "node does) while the smoke workflow trains `bc_p`, the job's old outputs already "
        "deleted; then its outputs put back as if the job had written them before dying",
        "after `snakemake --unlock`: without the profiles' `rerun-incomplete`, Snakemake "
        "refuses to go on (`IncompleteFilesException`); with them it schedules the interrupted "
        "job and everything after it (`train_bc_p`, `evaluate_bc_p`, `tables`, `plots`), even "
        "though its files are there",
        "every finished job; after the rerun nothing is left to do",
        ("tests/test_workflow.py::test_killed_job_is_not_taken_as_complete",),
        note="slow"),
    Checked(WORKFLOW,
        "Snakemake and its job killed (`kill -9` of the process group) at a seeded point of a "
        "one-environment, one-method workflow (just after Snakemake announces one of its jobs, "
        "picked with `random.Random(0)`, plus up to a second)",
        "the next run stops, exit status not 0, with `Error: Directory cannot be locked ...`: "
        "check that no other Snakemake runs there, run `snakemake --unlock`, run again",
        "after `--unlock` the same command finishes; its tables (`.md`, `.csv`, `.tex` under "
        "`results/tables`) equal an uninterrupted run's byte for byte",
        ("tests/test_workflow_kill.py::test_kill_9_of_snakemake_then_unlock_and_rerun_gives_the_same_tables",),
        note="slow"),
    Checked(WORKFLOW,
        "`touch` of every input of a finished smoke run (datasets, behaviour files, RTG "
        "regressors, models, `src/peda/**/*.py`)",
        "nothing reruns (checksums, not times; a copy or a fresh checkout changes only the "
        "times too, not tested apart)",
        "",
        ("tests/test_workflow.py::test_touch_without_change_reruns_nothing",),
        note="slow"),

]


# --- docs/faults.md -----------------------------------------------------------------------

DOC = Path(__file__).resolve().parents[1] / "docs" / "faults.md"
GENERATED = ("<!-- generated from tests/fault_catalogue.py (python -m tests.fault_catalogue "
             "--write); do not edit -->")
TITLE = "Fault injection: what was tried, what you see, what is kept"
INTRO = """\
Every row is a fault someone tried on purpose, with the test that tries it again on every
`pytest` run. The rules behind all of them: bad input is **one line** on stderr naming the
problem (`peda STAGE: error: ...`), **exit status 2**; an interrupted stage exits with
`128 + signal`; **nothing half-written** is left, because every stage writes to a
temporary file next to its output (`.NAME.PID....tmp`) and renames it into place
(`peda.provenance`, `peda.datasets.DatasetWriter`); a writer also deletes the temporary
files of NAME left by processes that no longer run (`kill -9`). This page is generated
from the catalogue `tests/fault_catalogue.py` (`python -m tests.fault_catalogue --write`;
`python -m tests.fault_catalogue` exits 1 when it is out of date), so a row exists only
where its test runs: a new failure mode gets a case there."""
CAMPAIGN_INTRO = """\
`tests/test_fault_harness.py` runs every case of the catalogue through the real command
line, each in a copy of a small workspace (a 4-trajectory Swimmer dataset, its pickle, its
RTG regressor, a 2-step `bc_p` model, a tiny behaviour ensemble, a results tree, a workflow
config, a 10-trajectory dataset with its shattered and trimmed variants and their results
for `ood-report`, a one-run budget study config, a behaviour work directory to pack, and
each writing stage's own earlier output): one case per fault and stage. Every case asserts
the exit status, exactly one stderr line `peda STAGE: error: ...` that names what the row
says (progress bars and a stage's own progress lines aside; an interrupted stage: the
interrupted line last), no traceback, no temporary file (and none named in the line), and
every file of the workspace unchanged (bytes and modification time) with nothing added.
Full-disk, read-only, permission and open-file errors are injected in the test's
subprocess only (`tests/faultinject`); the file-size limit (EFBIG), an output under a plain
file (ENOTDIR) and a directory as the output (EISDIR) are the real thing, and a disk that
fills after a writer checked its room is the file-size limit set at HDF5's first flush or
close. A signal at a random point stops the stage at one of the renames its uninterrupted
run makes, picked by a seed of the stage's name, and compares each file renamed before it
with that run's. Run it with `pytest tests/test_fault_harness.py` (a few minutes on two
cores; the cases are marked slow)."""


def render() -> str:
    """The campaign's table: one row per fault class, with the stages whose cases run."""
    rows = ["| fault tried | stages | what you see | what is kept | test |",
            "|---|---|---|---|---|"]
    for f in FAULTS:
        running = [s for s in f.stages if f.needs_of(s) not in PENDING]
        if not running:
            continue
        rows.append(f"| {f.tried} | {', '.join(f'`{s}`' for s in running)} | {f.seen}, exit "
                    f"{' or '.join(map(str, f.status))} | {f.kept} | "
                    f"`tests/test_fault_harness.py::test_fault[{f.key}-*]` |")
    return "\n".join(rows)


def _row(c: Checked) -> str:
    test = ", ".join(f"`{t}`" for t in c.tests) + (f" ({c.note})" if c.note else "")
    return "| " + " | ".join((c.tried, c.seen, c.kept, test)).replace("|  |", "| |") + " |"


def render_page() -> str:
    """docs/faults.md: the campaign's table, then each section's checked faults."""
    parts = [f"# {TITLE}", GENERATED, INTRO, "## The fault campaign", CAMPAIGN_INTRO, render()]
    for sec in SECTIONS:
        rows = [_row(c) for c in CHECKED if c.section is sec]
        parts += [f"## {sec.title}", textwrap.fill(sec.intro, 92, break_on_hyphens=False,
                                                   break_long_words=False),
                  "\n".join(["| fault tried | what you see | what is kept | test |",
                             "|---|---|---|---|", *rows])]
        if sec.after:
            parts.append(sec.after)
    return "\n\n".join(parts) + "\n"


def cited_tests() -> list[str]:
    """Every pytest node id a row of docs/faults.md names (the campaign's aside)."""
    return sorted({t for c in CHECKED for t in c.tests})


def main(argv: list[str]) -> int:
    new = render_page()
    if "--write" in argv:
        tmp = DOC.with_name(f".{DOC.name}.tmp")
        tmp.write_text(new)
        tmp.replace(DOC)
        return 0
    return 0 if DOC.exists() and DOC.read_text() == new else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
