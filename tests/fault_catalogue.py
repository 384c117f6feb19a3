"""The fault catalogue: every fault a user can cause, on every stage that can meet it.

tests/test_fault_harness.py runs each case through the real command line (``python -m
peda``) in a copy of a small workspace and asserts what the case promises: the exit status,
one stderr line ``peda STAGE: error: ...`` (or the interrupted line) matching ``see``, no
traceback, no temporary file, and every file that was there before (inputs and earlier
outputs) unchanged, bytes and modification time. The section "The fault campaign" of
docs/faults.md is rendered from this catalogue (``python -m tests.fault_catalogue --write``)
and a test checks it, so a row there exists only where its cases run.

A case whose behaviour another branch of issue 44 delivers names it in ``needs``; the harness
skips it while that name is in :data:`PENDING`.
"""

from __future__ import annotations

import re
import sys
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
READERS = ["fit-rtg", "train", "variant", "export-d4morl", "dataset-stats", "evaluate-behavior",
           "export-minari", "ood-report"]
#: The dataset a reader's dataset faults damage, where it is not DATASET (ood-report's
#: bands come from the variant file's record).
DATASET_OF = {"ood-report": OOD_VARIANT}
#: The result file a result fault damages, for each stage that reads metrics.
RESULT_OF = {"tables": "in/eval/bc_p/MO-Swimmer-v2_100_expert_uniform/seed0.json",
             "ood-report": f"in/ood-eval/bc_p/{SWIMMER}_{OOD_N}_expert_uniform_trimmed/seed0.json"}


@dataclass(frozen=True)
class Fault:
    """A fault class: what is done to the workspace or the command, on which stages.

    tests/test_fault_harness.py's ``prepare`` does the damage named by ``key`` to a copy of the
    workspace and gives the command's arguments; ``see`` is a regular expression the
    one line must match (``{path}``: the path the fault is about, ``{out}``: the stage's
    output); ``status`` the exit statuses accepted; ``signal`` a signal sent once the stage
    reaches its first rename; ``needs`` maps stages to the branch that delivers them (``*``:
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
    Fault("SIGTERM-twice", "SIGTERM at the same point, and a second SIGTERM while the stage "
          "removes its temporary file", tuple(WRITERS), r"interrupted by SIGTERM",
          "`peda STAGE: interrupted by SIGTERM; ...` last", KEPT, status=(143,),
          signal="SIGTERM-twice", needs={"*": OS}),
]

CASES = [(f, s) for f in FAULTS for s in f.stages]


def case_id(fault: Fault, stage: str) -> str:
    return f"{fault.key}-{stage}"


# --- docs/faults.md -----------------------------------------------------------------------

DOC = Path(__file__).resolve().parents[1] / "docs" / "faults.md"
BEGIN = "<!-- fault campaign: generated from tests/fault_catalogue.py, do not edit -->"
END = "<!-- end of fault campaign -->"


def render() -> str:
    """The campaign's table: one row per fault class, with the stages whose cases run."""
    rows = [BEGIN, "", "| fault tried | stages | what you see | what is kept | test |",
            "|---|---|---|---|---|"]
    for f in FAULTS:
        running = [s for s in f.stages if f.needs_of(s) not in PENDING]
        if not running:
            continue
        rows.append(f"| {f.tried} | {', '.join(f'`{s}`' for s in running)} | {f.seen}, exit "
                    f"{' or '.join(map(str, f.status))} | {f.kept} | "
                    f"`tests/test_fault_harness.py::test_fault[{f.key}-*]` |")
    return "\n".join([*rows, "", END])


def section(text: str) -> str:
    m = re.search(re.escape(BEGIN) + ".*?" + re.escape(END), text, re.S)
    if m is None:
        raise SystemExit(f"{DOC}: no fault campaign section ({BEGIN!r} ... {END!r})")
    return m.group(0)


def main(argv: list[str]) -> int:
    text = DOC.read_text()
    new = text.replace(section(text), render())
    if "--write" in argv:
        tmp = DOC.with_name(f".{DOC.name}.tmp")
        tmp.write_text(new)
        tmp.replace(DOC)
        return 0
    return 0 if new == text else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
