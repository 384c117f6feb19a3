"""The linear return regressor ``G = f(w)`` that sets the initial target at test time.

Paper, Appendix D ("Finding appropriate multi-objective RTG"): a linear regression from the
trajectory preference to its return vector, one output per objective, fitted on the expert
dataset and used for both qualities; the paper also suggests fitting it "only on the
best-performing trajectories for respective preferences" (``best_fraction`` here).
docs/methods.md "RTG regression" restates both.

Collinearity. Preferences lie on the simplex (``sum(w) = 1``), so the design matrix
``[w, 1]`` is singular and an unregularised fit of ``G = A w + b`` has no unique solution:
the authors' fitted coefficients were of order 1e11-1e14, the two halves cancelling. We
drop the last preference coordinate and fit ``G = B w[:-1] + c`` by least squares, which is
full rank whenever the preferences span the simplex. On the simplex the same map is the
homogeneous ``G = A w`` with ``A[:, i] = B[:, i] + c`` and ``A[:, -1] = c``; both forms are
written to the JSON (``coef``/``intercept`` and ``coef_simplex``).

File (``results/rtg/{dataset}.json``)::

    {"format": "peda-rtg", "version": 1, "env_id", "dataset", "n_obj", "features",
     "coef" (n_obj, n_obj-1), "intercept" (n_obj,), "coef_simplex" (n_obj, n_obj),
     "r2" (n_obj,), "rmse" (n_obj,), "return_mean" (n_obj,), "n_trajectories",
     "n_used", "best_fraction", "n_bins", "rank", "data_hash", "provenance"}
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from peda.provenance import read_json

FORMAT = "peda-rtg"
VERSION = 1
FEATURES = "w[:-1] + intercept"
#: Preference bins per axis for ``best_fraction`` (2 objectives: 20 bins of width 0.05).
DEFAULT_BINS = 20


class RTGError(ValueError):
    """A regressor file or fit input that is unusable (message names the file or field)."""


@dataclass
class RTGRegressor:
    """``predict(prefs (n, n_obj)) -> (n, n_obj)`` initial target returns, raw units."""

    env_id: str
    coef: np.ndarray        # (n_obj, n_obj - 1): weights on w[:-1]
    intercept: np.ndarray   # (n_obj,)
    r2: list = field(default_factory=list)
    rmse: list = field(default_factory=list)
    info: dict = field(default_factory=dict)

    @property
    def n_obj(self) -> int:
        return int(self.intercept.shape[0])

    @property
    def coef_simplex(self) -> np.ndarray:
        """``A`` with ``G = A @ w`` for ``w`` on the simplex (the paper's ``G = f(w)``)."""
        A = np.empty((self.n_obj, self.n_obj))
        A[:, :-1] = self.coef + self.intercept[:, None]
        A[:, -1] = self.intercept
        return A

    def predict(self, prefs) -> np.ndarray:
        prefs = np.asarray(prefs, dtype=np.float64)
        if prefs.ndim == 1:
            prefs = prefs[None]
        if prefs.ndim != 2 or prefs.shape[1] != self.n_obj:
            raise RTGError(f"preferences must have shape (n, {self.n_obj}), got {prefs.shape}")
        if not np.isfinite(prefs).all():
            raise RTGError("preferences contain NaN or inf")
        return prefs[:, :-1] @ self.coef.T + self.intercept

    # --- fitting ---------------------------------------------------------------------
    @classmethod
    def fit(cls, prefs, returns, env_id: str = "", **info) -> "RTGRegressor":
        """Least squares of ``returns`` on ``[prefs[:, :-1], 1]`` (see the module docstring)."""
        prefs = np.asarray(prefs, dtype=np.float64)
        returns = np.asarray(returns, dtype=np.float64)
        if prefs.ndim != 2 or returns.shape != prefs.shape:
            raise RTGError(f"preferences {prefs.shape} and returns {returns.shape} must both have "
                           "shape (n_traj, n_obj)")
        if prefs.shape[0] < 1:
            raise RTGError("no trajectories to fit the return regressor on")
        for name, a in (("preferences", prefs), ("returns", returns)):
            if not np.isfinite(a).all():
                i = int(np.flatnonzero(~np.isfinite(a).all(axis=1))[0])
                raise RTGError(f"trajectory {i}: {name} contain NaN or inf")
        n, n_obj = prefs.shape
        X = np.concatenate([prefs[:, :-1], np.ones((n, 1))], axis=1)
        # lstsq returns the minimum-norm solution when the preferences do not span the
        # simplex (e.g. one preference only): then the fit is the mean return, not 1e14s.
        sol, _, rank, _ = np.linalg.lstsq(X, returns, rcond=None)
        coef, intercept = sol[:-1].T.copy(), sol[-1].copy()
        pred = X @ sol
        ss_res = ((returns - pred) ** 2).sum(axis=0)
        ss_tot = ((returns - returns.mean(axis=0)) ** 2).sum(axis=0)
        r2 = [float(1 - r / t) if t > 0 else None for r, t in zip(ss_res, ss_tot)]
        rmse = [float(math.sqrt(r / n)) for r in ss_res]
        info = {"rank": int(rank), "n_used": int(n), **info}
        return cls(env_id, coef, intercept, r2, rmse, info)

    @classmethod
    def fit_dataset(cls, ds, best_fraction: float | None = None, n_bins: int = DEFAULT_BINS,
                    data_hash: str | None = None, dataset: str = "") -> "RTGRegressor":
        """Fit on all trajectories of ``ds``, or on the best ``best_fraction`` of each
        preference bin (:func:`best_per_bin`)."""
        idx = np.arange(ds.n_traj)
        if best_fraction is not None:
            idx = best_per_bin(ds.preferences, ds.returns, best_fraction, n_bins)
        return cls.fit(ds.preferences[idx], ds.returns[idx], env_id=ds.env_id,
                       n_trajectories=int(ds.n_traj), best_fraction=best_fraction,
                       n_bins=int(n_bins) if best_fraction is not None else None,
                       data_hash=data_hash, dataset=dataset,
                       return_mean=ds.returns.mean(axis=0).tolist())

    # --- file format -----------------------------------------------------------------
    def to_json(self) -> dict:
        return {
            "format": FORMAT, "version": VERSION, "env_id": self.env_id,
            "dataset": self.info.get("dataset", ""), "n_obj": self.n_obj, "features": FEATURES,
            "coef": self.coef.tolist(), "intercept": self.intercept.tolist(),
            "coef_simplex": self.coef_simplex.tolist(), "r2": self.r2, "rmse": self.rmse,
            **{k: v for k, v in self.info.items() if k != "dataset"},
        }

    @classmethod
    def from_json(cls, d: dict, source: str = "RTG regressor") -> "RTGRegressor":
        if not isinstance(d, dict) or d.get("format") != FORMAT:
            raise RTGError(f"{source}: not a peda RTG regressor (format is not {FORMAT!r})")
        if d.get("version") != VERSION:
            raise RTGError(f"{source}: unsupported version {d.get('version')!r}")
        try:
            coef = np.asarray(d["coef"], dtype=np.float64)
            intercept = np.asarray(d["intercept"], dtype=np.float64)
        except KeyError as e:
            raise RTGError(f"{source}: field {e.args[0]!r} is missing") from None
        except (TypeError, ValueError):
            raise RTGError(f"{source}: 'coef' / 'intercept' are not numeric arrays") from None
        n_obj = intercept.shape[0] if intercept.ndim == 1 else -1
        if n_obj < 2 or coef.shape != (n_obj, n_obj - 1):
            raise RTGError(f"{source}: 'coef' has shape {coef.shape}, 'intercept' {intercept.shape}; "
                           "expected (n_obj, n_obj-1) and (n_obj,)")
        if not (np.isfinite(coef).all() and np.isfinite(intercept).all()):
            raise RTGError(f"{source}: coefficients are not finite")
        skip = {"format", "version", "env_id", "n_obj", "features", "coef", "intercept",
                "coef_simplex", "r2", "rmse"}
        info = {k: v for k, v in d.items() if k not in skip}
        return cls(str(d.get("env_id", "")), coef, intercept, list(d.get("r2", [])),
                   list(d.get("rmse", [])), info)

    def save(self, path: str | os.PathLike, provenance: dict | None = None) -> Path:
        from peda.provenance import write_json_atomic

        d = self.to_json()
        if provenance is not None:
            d["provenance"] = provenance
        return write_json_atomic(path, d)

    @classmethod
    def load(cls, path: str | os.PathLike) -> "RTGRegressor":
        d = read_json(path, "RTG regressor file", RTGError)
        return cls.from_json(d, str(path))


def best_per_bin(prefs: np.ndarray, returns: np.ndarray, fraction: float,
                 n_bins: int = DEFAULT_BINS) -> np.ndarray:
    """Indices of the best ``fraction`` of trajectories in every preference bin.

    Bins: ``floor(w[i] * n_bins)`` for each of the first ``n_obj - 1`` coordinates (the
    last one is implied by the simplex). "Best" is the utility ``w . G`` of a trajectory
    under its own preference, raw units (Appendix D: "the best-performing trajectories
    for respective preferences"). Each non-empty bin keeps at least one trajectory.
    """
    if not (0.0 < fraction <= 1.0):
        raise RTGError(f"best fraction must be in (0, 1], got {fraction}")
    if n_bins < 1:
        raise RTGError(f"number of preference bins must be >= 1, got {n_bins}")
    prefs = np.asarray(prefs, dtype=np.float64)
    utility = (prefs * np.asarray(returns, dtype=np.float64)).sum(axis=1)
    cells = np.minimum((prefs[:, :-1] * n_bins).astype(np.int64), n_bins - 1)
    key = np.ravel_multi_index(cells.T, (n_bins,) * cells.shape[1]) if cells.shape[1] else \
        np.zeros(len(prefs), np.int64)
    # Sort by bin, then by descending utility (stable: ties keep file order).
    order = np.lexsort((-utility, key))
    k_sorted = key[order]
    first = np.r_[0, np.flatnonzero(np.diff(k_sorted)) + 1]
    counts = np.diff(np.r_[first, len(order)])
    keep_n = np.maximum(1, np.ceil(counts * fraction - 1e-9).astype(np.int64))
    rank = np.arange(len(order)) - np.repeat(first, counts)
    return np.sort(order[rank < np.repeat(keep_n, counts)])


# --- CLI -------------------------------------------------------------------------------
def add_cli(sub) -> None:
    p = sub.add_parser("fit-rtg", help="fit the linear return regressor G = f(w) on a dataset",
                       description="Fit G = f(w) (paper Appendix D) on a dataset's trajectories "
                                   "and write it as JSON.")
    p.add_argument("--dataset", required=True, help="dataset .h5 to fit on (the paper: expert)")
    p.add_argument("--out", required=True, help="output JSON, e.g. results/rtg/NAME.json")
    p.add_argument("--best-fraction", type=float, default=None,
                   help="fit only on the best fraction of trajectories per preference bin")
    p.add_argument("--n-bins", type=int, default=DEFAULT_BINS,
                   help="preference bins per axis for --best-fraction")
    p.set_defaults(func=_cli_fit)


def _cli_fit(args) -> int:
    import peda.datasets as datasets
    from peda.provenance import provenance

    ds = datasets.load(args.dataset)
    reg = RTGRegressor.fit_dataset(ds, args.best_fraction, args.n_bins,
                                   data_hash=datasets.identity(ds),
                                   dataset=Path(args.dataset).stem)
    prov = provenance(inputs={"dataset": args.dataset},
                      config={"best_fraction": args.best_fraction, "n_bins": args.n_bins})
    reg.save(args.out, prov)
    r2 = ", ".join("n/a" if r is None else f"{r:.3f}" for r in reg.r2)
    print(f"{args.out}: fitted on {reg.info['n_used']}/{ds.n_traj} trajectories, R^2 per "
          f"objective [{r2}]")
    return 0
