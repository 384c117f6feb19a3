"""``data/behavior/REPORT.md``: what the shipped behaviour ensembles reach.

Per environment: number of policies, total training env steps and wall time, the hypervolume
of the ensemble's G points (reference 0) and that hypervolume as a share of the paper's B for
the expert datasets (:mod:`peda.anchors`) against the project's target, plus a front plot
``front_{env}.png`` and, where the training work directory is present, the share of B as
training went on (``training_curves.png``, from the archive's evaluated snapshots).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from peda.anchors import has_paper_numbers, paper_hypervolume
from peda.behavior.ensemble import EnsembleError, load_ensemble
from peda.envs import ENV_IDS, get_spec, get_task
from peda.metrics import hypervolume, pareto_mask
from peda.provenance import read_json, write_text_atomic


def target_share(env_id: str) -> float | None:
    """The ensemble's hypervolume target as a share of the paper's expert B (the project's
    goal for its own behaviour policies, declared with the environment; the paper's PGMORL
    ensembles are 100 % by definition), or None."""
    return get_spec(env_id).behavior_target


def ensemble_summary(env_id: str, root) -> dict:
    ens = load_ensemble(env_id, root=root)
    hv = hypervolume(ens.G)
    paper = paper_hypervolume(env_id, "expert", "B") if has_paper_numbers(env_id) else None
    train_steps = [r["train_steps"] for r in ens.records if "train_steps" in r]
    return {
        "env_id": env_id, "n_policies": ens.n_policies,
        "n_archived": ens.meta.get("n_archived"),
        "total_env_steps": ens.meta.get("total_env_steps"),
        "training_wall_s": ens.meta.get("training_wall_s"),
        "steps_per_weight": ens.meta.get("config", {}).get("steps_per_weight"),
        "hypervolume": hv, "paper_B": paper, "share_of_paper_B": None if paper is None else hv / paper,
        "G": ens.G, "max_train_steps": max(train_steps, default=None),
        "config": ens.meta.get("config"),
        "extra_runs": ens.meta.get("extra_runs"),
    }


def training_curve(env_id: str, work_dir) -> tuple[np.ndarray, np.ndarray] | None:
    """``(total env steps, hypervolume of the archive so far)`` after every archived snapshot.

    Read from the training state (``{work_dir}/{env}/state.json``, unpacked from
    ``{work_dir}.tar.gz`` where the directory does not exist), then that of each extra run
    (``{work_dir}/{env}@{run}/``, trained after it); None when the main run is absent. The
    archive's G are the snapshot evaluations (same protocol as the shipped G).
    """
    from peda.behavior.train import extra_run_states, unpack_work_dir

    path = unpack_work_dir(work_dir) / env_id / "state.json"
    if not path.is_file():
        return None
    runs = {None: read_json(path, "behaviour training state"),
            **extra_run_states(env_id, work_dir)}
    archive = [(run, a) for run, state in runs.items() for a in state["archive"]]
    if not archive:
        return None
    latest: dict[tuple, int] = {}
    steps, hv, front = [], [], np.zeros((0, len(archive[0][1]["G"])))
    for run, a in archive:
        latest[(run, a["weight_index"])] = a["steps"]
        front = np.vstack([front, a["G"]])
        front = front[pareto_mask(front)]
        steps.append(sum(latest.values()))
        hv.append(hypervolume(front))
    return np.asarray(steps), np.asarray(hv)


def _save_png(fig, path: Path) -> None:
    """``fig`` as a PNG at ``path``, atomically (temporary file, then rename): a stopped
    report leaves the previous figure, never a partial one."""
    import io

    from peda.provenance import write_bytes_atomic

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120)
    write_bytes_atomic(path, buf.getvalue())


def plot_training_curves(curves: dict[str, tuple[np.ndarray, np.ndarray]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for env_id, (steps, hv) in curves.items():
        share = 100 * hv / paper_hypervolume(env_id, "expert", "B")
        (line,) = ax.plot(steps / 1e6, share, lw=1.2, label=env_id)
        if target_share(env_id) is not None:
            ax.axhline(100 * target_share(env_id), color=line.get_color(), lw=0.6, ls=":")
    ax.set_xlabel("training env steps (millions)")
    ax.set_ylabel("archive hypervolume, % of paper B")
    ax.set_title("Behaviour training (dotted: targets)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save_png(fig, path)
    plt.close(fig)


def plot_front(summary: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    G = summary["G"]
    names = get_task(summary["env_id"]).objective_names
    fig = plt.figure(figsize=(4.5, 4))
    if G.shape[1] == 2:
        ax = fig.add_subplot()
        order = np.argsort(G[:, 0])
        ax.plot(G[order, 0], G[order, 1], "o-", ms=3, lw=0.8)
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
    else:
        ax = fig.add_subplot(projection="3d")
        ax.scatter(G[:, 0], G[:, 1], G[:, 2], s=6)
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        ax.set_zlabel(names[2])
    share = summary["share_of_paper_B"]
    ax.set_title(f"{summary['env_id']}: {summary['n_policies']} policies"
                 + ("" if share is None else f", {100 * share:.0f}% of paper B"), fontsize=9)
    fig.tight_layout()
    _save_png(fig, path)
    plt.close(fig)


def _count(n) -> str:
    return "-" if n is None else f"{n:,}"


def write_report(root="data/behavior", envs=None, work_dir="data/behavior_train") -> Path:
    root = Path(root)
    rows, missing, curves = [], [], {}
    for env_id in envs or ENV_IDS:
        try:
            s = ensemble_summary(env_id, root)
        except EnsembleError as e:
            missing.append(f"- {env_id}: {e}")
            continue
        plot_front(s, root / f"front_{env_id}.png")
        rows.append(s)
        curve = training_curve(env_id, work_dir) if has_paper_numbers(env_id) else None
        if curve is not None:  # drawn as a share of the paper's B
            curves[env_id] = curve
    lines = [
        "# Behaviour ensembles", "",
        "Generated by `peda behavior-report` from the shipped `data/behavior/{env}/` files.",
        "Hypervolume: reference point 0, on the ensemble's evaluated return vectors G (5 episodes,",
        "reset noise, deterministic action). Paper B: the paper's behaviour-policy hypervolume on",
        "the expert High-H datasets (its Table 1).", "",
        "| env | policies | archived | steps/weight | total env steps | wall (h) | HV | scale | paper B | share of paper B | target | front |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    notes = []
    for s in rows:
        sc = get_spec(s["env_id"]).hv_scale
        wall = (s["training_wall_s"] or 0) / 3600
        share, target = s["share_of_paper_B"], target_share(s["env_id"])
        paper = "- | -" if share is None else f"{s['paper_B'] / sc:.2f} | {100 * share:.0f}%"
        goal = ("-" if share is None or target is None else
                f"{100 * target:.0f}% ({'met' if share >= target else 'not met'})")
        lines.append(
            f"| {s['env_id']} | {s['n_policies']} | {_count(s['n_archived'])} | "
            f"{_count(s['max_train_steps'])} | {_count(s['total_env_steps'])} | {wall:.2f} | {s['hypervolume'] / sc:.2f} | x{sc:.0e} | "
            f"{paper} | {goal} | "
            f"![front](front_{s['env_id']}.png) |")
        init_from = (s["config"] or {}).get("init_from")
        if init_from:
            notes.append(f"- {s['env_id']}: every weight started from a trained {init_from} "
                         f"policy (`init_from`); its steps are not counted here.")
        for run, info in (s.get("extra_runs") or {}).items():
            weights = ", ".join("(" + ", ".join(f"{x:g}" for x in w) + ")"
                                for w in info["config"]["weights"])
            notes.append(f"- {s['env_id']}: {info['policies_shipped']} of the {s['n_policies']} "
                         f"policies come from the extra run `{run}` (weights {weights}; "
                         f"{_count(info['total_env_steps'])} env steps, counted above), whose "
                         f"archive joins the main run's.")
    if notes:
        lines += ["", *notes]
    if curves:
        plot_training_curves(curves, root / "training_curves.png")
        lines += ["", "Hypervolume of the archive as training went on (from "
                  f"`{work_dir}/{{env}}/state.json`):", "",
                  "![training curves](training_curves.png)"]
    if missing:
        lines += ["", "Not shipped yet:", *missing]
    path = root / "REPORT.md"
    write_text_atomic(path, "\n".join(lines) + "\n")
    return path
